#pragma once

#include <cstddef>
#include <vector>

#include "core/localization/bearing_masks.hpp"
#include "core/localization/detection_frame.hpp"
#include "core/localization/particle_set.hpp"
#include "core/map/occupancy_grid.hpp"

namespace floorcue {

struct SemanticConfig {
  // d given to a cue whose class is not visible from the particle's cell (or a particle off
  // the map). Eq. (4) gives d in [0, 2] for a visible class; the reference adds 10 to a
  // distance whose visible range is [0, 1], i.e. its likelihood for a lone unseen cue is
  // exp(-10), which this default reproduces: 5 times the worst visible cue.
  double not_visible_distance = 10.0;
  // A detector errs: it misses, confuses and imagines objects, and the map's rectangles are
  // off by up to the paper's errors (Sec. III-B). Each cue's likelihood is a mixture of the
  // paper's with this floor, p_k = (1 - outlier) exp(-d_k) + outlier, so that one wrong cue
  // costs at most a factor 1 / outlier instead of exp(-10). 0 = the paper's model exactly.
  double outlier_probability = 0.05;
};

// The semantic visibility model (paper Sec. III-D): for a cue with base-frame bearing b^ seen
// from pose (x, y, theta), the world bearing is theta + b^ and
//   d = 1 - max_{b in B(cell, class)} cos(b - (theta + b^))        (Eq. 3-4)
//   p_S = exp(-d)                                                  (Eq. 5)
// and the cues of one observation combine by the geometric mean (Eq. 6):
//   p(z^S | x) = exp(-(1/K) sum_k d_k).
// With SemanticConfig::outlier_probability e > 0 each p_S is (1 - e) exp(-d) + e and the
// geometric mean is taken of those: exp((1/K) sum_k log p_k).
class SemanticModel {
 public:
  // `masks` must cover `grid` cell for cell (Error otherwise); both must outlive the model.
  SemanticModel(const BearingMasks& masks, const OccupancyGrid& grid, SemanticConfig config);

  // d of Eq. (4) for one cue, or the not-visible distance (with outliers: -log p_k).
  [[nodiscard]] double distance(const Pose2& pose, const SemanticCue& cue) const;
  // Eq. (5) + (6); 1 for no cues.
  [[nodiscard]] double likelihood(const Pose2& pose, const std::vector<SemanticCue>& cues) const;
  // weight[i] *= likelihood(pose i) for particles [begin, end).
  void reweight(ParticleSet& particles, size_t begin, size_t end, const std::vector<SemanticCue>& cues) const;

 private:
  // -log p_k as a function of the best cosine c in [-1, 1] (d = 1 - c) with outliers, at
  // kLogTableSize evenly spaced cosines, looked up at the nearest (an error below 0.001 in
  // -log p); without outliers the hot loop uses d = 1 - c itself.
  static constexpr int kLogTableSize = 1025;
  template <bool kOutliers>
  void reweight_impl(ParticleSet& particles, size_t begin, size_t end, const std::vector<SemanticCue>& cues) const;

  const BearingMasks& masks_;
  SemanticConfig config_;
  std::vector<float> neg_log_p_;  // kLogTableSize entries
  double log_p_not_visible_ = 0.0;
  int width_ = 0;
  int height_ = 0;
  double origin_x_m_ = 0.0;
  double origin_y_m_ = 0.0;
  double cells_per_m_ = 0.0;
};

}  // namespace floorcue
