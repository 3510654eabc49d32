#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/localization/random.hpp"
#include "core/log/log_records.hpp"
#include "core/map/semantic_map.hpp"
#include "core/signs/sign_reading.hpp"

namespace floorcue::sim {

// The text recogniser (issue 28; TMCL's DB detector + CRNN recogniser, Zimmerman et al. 2022),
// as it errs: it misses signs, reads part of a string, confuses look-alike characters, and
// reads text that is on no sign (posters, notes, labels). A sign is read only within the
// reading distance and angle, in view and in line of sight (sign_reading.hpp).
struct TextReaderModel {
  bool enabled = true;                  // a map without signs gives no reads either way
  SignReadingConfig reading;            // 0.5-4 m, 60 degrees off the sign's normal
  double read_probability = 0.6;        // of a readable sign near the camera; halves at max range
  double partial_probability = 0.15;    // the read loses characters at its start or its end
  double confusion_probability = 0.05;  // per character: 0/O, 1/l/I, 5/S, 8/B
  double spurious_per_image = 0.03;     // Poisson rate of reads of text on no sign
  double confidence_mean = 0.8;         // true reads: Gaussian, clipped to [0.05, 1]
  double confidence_sigma = 0.1;
  double spurious_confidence_mean = 0.5;
  double bbox_sigma_px = 3.0;  // noise of the box's left and right columns
  double sign_width_m = 0.3;   // the plaque, for the box
};

// One camera of the rig as the simulator sees it: its bearing limits.
struct CameraView {
  const CameraInfo* info = nullptr;
  double left_rad = 0.0;   // bearing of column 0
  double right_rad = 0.0;  // bearing of the last column
};

// The image columns [u_min, u_max] of what is seen between bearings lo <= hi (camera frame):
// each edge with Gaussian noise of sigma_px (u_min's drawn first), clipped to the image, at
// least one pixel wide. The object detector's boxes and the text reads' share it.
[[nodiscard]] std::pair<double, double> noisy_columns(const CameraInfo& ci, double lo, double hi, double sigma_px,
                                                      Rng& rng);

class TextReaderSim {
 public:
  // The signs of `level` (they hang where the map says: signs are screwed to walls), seen
  // through `sight` (walls and closed doors of the world).
  TextReaderSim(const Level& level, const OccupancyGrid& sight, const TextReaderModel& model);

  // The reads of one image taken from `camera_pose` (map frame).
  [[nodiscard]] std::vector<TextRead> read(const CameraView& camera, const Pose2& camera_pose, Rng& rng) const;

  // The string as the recogniser returns it: partial, with confusions (exposed for tests).
  [[nodiscard]] std::string garble(const std::string& text, Rng& rng) const;

 private:
  struct Plaque {
    Sign sign;
    std::string text;
  };
  double confidence(Rng& rng, double mean) const;

  const OccupancyGrid& sight_;
  TextReaderModel model_;
  std::vector<Plaque> plaques_;
};

}  // namespace floorcue::sim
