#include "core/localization/likelihood_field_model.hpp"

#include <algorithm>
#include <cmath>

#include "core/localization/distance_field.hpp"

namespace floorcue {

LikelihoodFieldModel::LikelihoodFieldModel(const OccupancyGrid& grid, LikelihoodFieldConfig config,
                                           double range_max_m)
    : config_(config),
      width_(grid.width_px()),
      height_(grid.height_px()),
      origin_x_m_(grid.origin_m().x()),
      origin_y_m_(grid.origin_m().y()),
      cells_per_m_(1.0 / grid.resolution_m_per_px()) {
  // nav2's map_update_cspace: the distance from each cell's centre to the nearest occupied
  // cell's centre (every occupied cell, not only wall boundaries; unknown cells are not
  // obstacles), truncated at laser_likelihood_max_dist.
  const DistanceField edt = DistanceField::build(grid, EdtObstacles::kOccupied);
  const double inv_two_var = 1.0 / (2.0 * config_.sigma_hit_m * config_.sigma_hit_m);
  const double rand = config_.z_rand / range_max_m;
  const auto pz_of = [&](double d_m) {
    const double d = std::min(d_m, config_.max_dist_m);
    return config_.z_hit * std::exp(-d * d * inv_two_var) + rand;
  };
  const auto w = static_cast<size_t>(width_);
  pz_.resize(w * static_cast<size_t>(height_) + 1);
  for (int row = 0; row < height_; ++row) {
    const auto bottom_row = static_cast<size_t>(height_ - 1 - row);
    for (int col = 0; col < width_; ++col)
      pz_[bottom_row * w + static_cast<size_t>(col)] = pz_of(static_cast<double>(edt.distance_m(col, row)));
  }
  pz_.back() = pz_of(config_.max_dist_m);
}

double LikelihoodFieldModel::beam_probability(double x_m, double y_m) const {
  const int col = static_cast<int>(std::floor((x_m - origin_x_m_) * cells_per_m_));
  const int row = static_cast<int>(std::floor((y_m - origin_y_m_) * cells_per_m_));
  const bool inside = col >= 0 && row >= 0 && col < width_ && row < height_;
  return pz_[inside ? static_cast<size_t>(row) * static_cast<size_t>(width_) + static_cast<size_t>(col)
                    : pz_.size() - 1];
}

double LikelihoodFieldModel::likelihood(const Pose2& pose, const BeamEnds& ends) const {
  const double c = std::cos(pose.yaw_rad);
  const double s = std::sin(pose.yaw_rad);
  double p = 1.0;
  for (size_t k = 0; k < ends.size(); ++k) {
    const auto bx = static_cast<double>(ends.x_m[k]);
    const auto by = static_cast<double>(ends.y_m[k]);
    const double pz = beam_probability(pose.x_m + c * bx - s * by, pose.y_m + s * bx + c * by);
    p += pz * pz * pz;
  }
  return p;
}

void LikelihoodFieldModel::reweight(ParticleSet& particles, size_t begin, size_t end,
                                    const BeamEnds& ends) const {
  for (size_t i = begin; i < end; ++i) particles.weight[i] *= likelihood(particles.pose(i), ends);
}

}  // namespace floorcue
