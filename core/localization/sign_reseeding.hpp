#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/localization/particle_set.hpp"
#include "core/localization/random.hpp"
#include "core/log/log_records.hpp"
#include "core/map/semantic_map.hpp"
#include "core/localization/text_model.hpp"

namespace floorcue {

// TMCL's use of text (Zimmerman et al., IROS 2022), as the paper's code does it
// (PlaceRecognition::Match + ReNMCL::Relocalize, ../shared/notes/reference-implementation.md):
// a read that matches sign texts (paper_text_matches) and differs from the last (camera,
// match) pair replaces the weakest `injection_ratio` of the particles with particles where a
// matched sign can be read from. There is no text likelihood in the weights.
//
// Two things beat the code: particles go to the cells the sign is readable from
// (sign_reading.hpp), not the bounding box of the paper's TextMaps, and each faces the sign
// through the camera that read it, at the read's bearing (the code uses one heading per sign).

class SignReseeder {
 public:
  SignReseeder(const Level& level, const LogHeader& header, const TextConfig& config);

  [[nodiscard]] bool empty() const { return signs_.empty(); }
  // Applies the record's reads to `particles` (weights normalised before and after); returns
  // how many particles were replaced. With `explained_weight` >= 0, a match is skipped when at
  // least that share of the weight lies in cells a matched sign can be read from.
  size_t apply(const TextRecord& record, ParticleSet& particles, Rng& rng, double explained_weight = -1.0);

 private:
  struct ReadableSign {
    Point2 position;
    std::vector<Point2> cells;  // centres of the free cells it can be read from
    std::vector<size_t> indices;  // the same cells' grid indices, ascending
  };

  const OccupancyGrid& grid_;
  TextConfig config_;
  std::vector<Pose2> camera_poses_;  // in base, by header camera index
  std::vector<CameraInfo> cameras_;
  std::vector<std::string> texts_;   // by sign
  std::vector<ReadableSign> signs_;  // by sign
  std::optional<std::pair<int, std::vector<size_t>>> last_match_;
};

}  // namespace floorcue
