#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/localization/particle_set.hpp"
#include "core/log/log_records.hpp"
#include "core/map/semantic_map.hpp"
#include "core/signs/sign_reading.hpp"

namespace floorcue {

// The text likelihood (issue 28), which smcl and hsmcl use when the map has signs: a read
// supports the poses from which a sign it resembles can be read, at the bearing it was read.
// Per read r of a frame, at a particle x:
//   l(r | x) = epsilon + max_s [ sim(r, s) >= min_similarity ] sim(r, s) readable(s, x) exp(-db^2 / (2 sigma_b^2))
// with sim the folded edit-distance similarity (text_match.hpp), readable(s, x) whether x's
// cell can read sign s (sign_reading.hpp), and db the difference between the read's bearing
// and the bearing of s from x's camera (0 when the read has none). epsilon stands for text on
// no sign: a read that resembles no sign weighs every particle alike. The frame's likelihood
// is the product over its reads. Unlike tmcl's substring rule, a partial read or one with
// look-alike characters still counts, by its similarity.
struct TextLikelihoodConfig {
  bool enabled = true;            // smcl / hsmcl use it when the map has readable signs
  double min_similarity = 0.6;    // reads less like a sign than this say nothing about it
  double epsilon = 0.1;           // the likelihood of a read that no sign explains
  double bearing_sigma_rad = 0.15;
};

// What the localizer does with text records (docs/log-text-records.md): tmcl re-seeds
// (sign_reseeding.hpp), smcl and hsmcl weigh by the text likelihood above.
struct TextConfig {
  double min_confidence = 0.5;  // reads below this are ignored
  // tmcl: share of the particles a new match replaces. The paper's code uses 0.2 in its
  // constructors (0.5 is its class default).
  double injection_ratio = 0.2;
  double yaw_sigma_rad = 0.1;  // tmcl: noise of a re-seeded particle's heading about facing the sign
  SignReadingConfig reading;   // where a sign can be read from (as the simulator reads them)
  TextLikelihoodConfig likelihood;
  // smcl and hsmcl also re-seed as tmcl does, where the map has signs: the likelihood alone
  // only weighs particles that are already near a sign (docs/localizer.md, "Text signs").
  bool reseed = true;
  // ... unless this share of the weight already lies where a matched sign can be read from:
  // the belief explains the read, and moving particles would only blur it. tmcl too: the
  // paper's code re-seeds at every new match (negative = always, as the code).
  double explained_weight = 0.5;
};

class TextModel {
 public:
  TextModel(const Level& level, const LogHeader& header, const SignReadingConfig& reading,
            const TextLikelihoodConfig& config);

  [[nodiscard]] bool empty() const { return signs_.empty(); }

  // The reads of one record that resemble a sign; empty = nothing to weigh.
  struct Cue {
    Pose2 camera;                       // in base
    std::optional<double> bearing_rad;  // in the camera frame
    std::vector<std::pair<size_t, double>> signs;  // (sign, similarity >= min_similarity)
  };
  [[nodiscard]] std::vector<Cue> cues(const TextRecord& record, double min_confidence) const;

  // Multiplies the weights of particles [begin, end) by the likelihood of `cues`.
  void reweight(ParticleSet& particles, size_t begin, size_t end, const std::vector<Cue>& cues) const;

 private:
  struct ReadableSign {
    std::string text;
    Point2 position;
    int col0 = 0, row0 = 0, cols = 0, rows = 0;  // box of its readable cells
    std::vector<uint8_t> readable;               // cols x rows, row-major
    [[nodiscard]] bool at(int col, int row) const {
      const int c = col - col0;
      const int r = row - row0;
      return c >= 0 && r >= 0 && c < cols && r < rows && readable[static_cast<size_t>(r * cols + c)] != 0;
    }
  };

  const OccupancyGrid& grid_;
  TextLikelihoodConfig config_;
  std::vector<CameraInfo> cameras_;
  std::vector<ReadableSign> signs_;
};

}  // namespace floorcue
