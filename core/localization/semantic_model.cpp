#include "core/localization/semantic_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/common/error.hpp"

namespace floorcue {

SemanticModel::SemanticModel(const BearingMasks& masks, const OccupancyGrid& grid, SemanticConfig config)
    : masks_(masks),
      config_(config),
      width_(grid.width_px()),
      height_(grid.height_px()),
      origin_x_m_(grid.origin_m().x()),
      origin_y_m_(grid.origin_m().y()),
      cells_per_m_(1.0 / grid.resolution_m_per_px()) {
  const double e = config_.outlier_probability;
  if (!(e >= 0.0 && e < 1.0)) throw Error("semantic.outlier_probability must be in [0, 1)");
  const auto log_p = [e](double d) { return e == 0.0 ? -d : std::log((1.0 - e) * std::exp(-d) + e); };
  for (int i = 0; i < kLogTableSize; ++i) {
    const double c = -1.0 + 2.0 * i / (kLogTableSize - 1);
    neg_log_p_.push_back(static_cast<float>(-log_p(1.0 - c)));
  }
  log_p_not_visible_ = log_p(config_.not_visible_distance);
  if (masks.width_px() != width_ || masks.height_px() != height_) {
    throw Error("the visibility map (" + std::to_string(masks.width_px()) + " x " +
                std::to_string(masks.height_px()) + " cells) does not match the floor plan (" +
                std::to_string(width_) + " x " + std::to_string(height_) + ")");
  }
}

double SemanticModel::distance(const Pose2& pose, const SemanticCue& cue) const {
  ParticleSet one;
  one.resize(1);
  one.set_pose(0, pose);
  one.weight[0] = 1.0;
  reweight(one, 0, 1, {cue});
  return -std::log(one.weight[0]);
}

double SemanticModel::likelihood(const Pose2& pose, const std::vector<SemanticCue>& cues) const {
  ParticleSet one;
  one.resize(1);
  one.set_pose(0, pose);
  one.weight[0] = 1.0;
  reweight(one, 0, 1, cues);
  return one.weight[0];
}

void SemanticModel::reweight(ParticleSet& particles, size_t begin, size_t end,
                             const std::vector<SemanticCue>& cues) const {
  if (config_.outlier_probability > 0.0) {
    reweight_impl<true>(particles, begin, end, cues);
  } else {
    reweight_impl<false>(particles, begin, end, cues);
  }
}

template <bool kOutliers>
void SemanticModel::reweight_impl(ParticleSet& particles, size_t begin, size_t end,
                                  const std::vector<SemanticCue>& cues) const {
  const size_t k_cues = cues.size();
  if (k_cues == 0) return;
  const double penalty = -log_p_not_visible_;
  const double inv_k = 1.0 / static_cast<double>(k_cues);
  // The masks of a particle's cell are a likely cache miss (the map is megabytes, particles
  // are scattered): ask for the cell a few particles ahead while this one is computed.
  constexpr size_t kAhead = 8;
  // Flat index of particle i's cell, -1 off the grid (or not a number). floor(v) is in
  // [0, n) exactly when v is, so a truncation does.
  const double width = width_;
  const double height = height_;
  const auto cell_index = [&](size_t i) -> long {
    const double fx = (particles.x_m[i] - origin_x_m_) * cells_per_m_;
    const double fy = (particles.y_m[i] - origin_y_m_) * cells_per_m_;
    if (!(fx >= 0.0 && fx < width && fy >= 0.0 && fy < height)) return -1;
    return static_cast<long>(height_ - 1 - static_cast<int>(fy)) * width_ + static_cast<int>(fx);
  };
  for (size_t i = begin; i < end; ++i) {
    if (i + kAhead < end) {
      const long ahead = cell_index(i + kAhead);
      if (ahead >= 0) __builtin_prefetch(masks_.cell(static_cast<size_t>(ahead)));
    }
    const double yaw = particles.yaw_rad[i];
    const long here = cell_index(i);
    double sum_d = 0.0;
    if (here < 0) {
      sum_d = penalty * static_cast<double>(k_cues);
    } else {
      const uint64_t* cell = masks_.cell(static_cast<size_t>(here));
      for (size_t k = 0; k < k_cues; ++k) {
        const uint64_t mask = cell[cues[k].class_index];
        // World bearing theta + b^ as a fraction of a turn (both angles are in (-pi, pi]).
        const float cosine = masks_.best_cosine_at(mask, turn_of(yaw + cues[k].bearing_rad));
        if constexpr (kOutliers) {
          // Nearest table entry of the cosine (in [-1, 1]; the clamp guards the rounding).
          const int entry = std::clamp(static_cast<int>((cosine + 1.0F) * (0.5F * (kLogTableSize - 1)) + 0.5F), 0,
                                   kLogTableSize - 1);
          sum_d += mask == 0 ? penalty : static_cast<double>(neg_log_p_[static_cast<size_t>(entry)]);
        } else {
          sum_d += mask == 0 ? penalty : 1.0 - static_cast<double>(cosine);  // Eq. (4)
        }
      }
    }
    particles.weight[i] *= std::exp(-sum_d * inv_k);  // Eq. (5) and (6)
  }
}

}  // namespace floorcue
