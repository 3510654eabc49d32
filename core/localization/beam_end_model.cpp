#include "core/localization/beam_end_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace floorcue {

BeamEndModel::BeamEndModel(const OccupancyGrid& grid, BeamEndConfig config)
    : config_(config),
      edt_(DistanceField::build(grid, config.obstacles)),
      width_(grid.width_px()),
      height_(grid.height_px()),
      origin_x_m_(grid.origin_m().x()),
      origin_y_m_(grid.origin_m().y()),
      cells_per_m_(1.0 / grid.resolution_m_per_px()),
      norm_(1.0 / (std::sqrt(2.0 * std::numbers::pi) * config.sigma_obs_m)) {
  const double inv_two_var = 1.0 / (2.0 * config_.sigma_obs_m * config_.sigma_obs_m);
  const auto cost_of = [&](double d_m) {
    const double d = std::min(d_m, config_.r_max_m);
    return static_cast<float>(d * d * inv_two_var);
  };
  const auto w = static_cast<size_t>(width_);
  cost_.resize(w * static_cast<size_t>(height_) + 1);
  for (int row = 0; row < height_; ++row) {
    const auto bottom_row = static_cast<size_t>(height_ - 1 - row);
    for (int col = 0; col < width_; ++col)
      cost_[bottom_row * w + static_cast<size_t>(col)] = cost_of(edt_.distance_m(col, row));
  }
  cost_.back() = cost_of(config_.r_max_m);
}

float BeamEndModel::cost_at(double x_m, double y_m) const {
  const int col = static_cast<int>(std::floor((x_m - origin_x_m_) * cells_per_m_));
  const int row = static_cast<int>(std::floor((y_m - origin_y_m_) * cells_per_m_));
  const bool inside = col >= 0 && row >= 0 && col < width_ && row < height_;
  const size_t idx = inside
                         ? static_cast<size_t>(row) * static_cast<size_t>(width_) + static_cast<size_t>(col)
                         : cost_.size() - 1;
  return cost_[idx];
}

double BeamEndModel::beam_likelihood(double x_m, double y_m) const {
  return norm_ * std::exp(-static_cast<double>(cost_at(x_m, y_m)));
}

double BeamEndModel::truncated_distance_m(double x_m, double y_m) const {
  return std::sqrt(2.0 * static_cast<double>(cost_at(x_m, y_m))) * config_.sigma_obs_m;
}

double BeamEndModel::likelihood(const Pose2& pose, const BeamEnds& ends) const {
  ParticleSet one;
  one.resize(1);
  one.set_pose(0, pose);
  one.weight[0] = 1.0;
  reweight(one, 0, 1, ends);
  return one.weight[0];
}

void BeamEndModel::reweight(ParticleSet& particles, size_t begin, size_t end, const BeamEnds& ends) const {
  reweight(particles, begin, end, ends, active_simd_path());
}

void BeamEndModel::reweight(ParticleSet& particles, size_t begin, size_t end, const BeamEnds& ends,
                            SimdPath path) const {
  const size_t k_beams = ends.size();
  if (k_beams == 0 || begin >= end) return;
  // Beam end points in cells, so that the inner loop is two multiply-adds and a lookup.
  std::vector<float> bx(k_beams);
  std::vector<float> by(k_beams);
  const auto scale = static_cast<float>(cells_per_m_);
  for (size_t k = 0; k < k_beams; ++k) {
    bx[k] = ends.x_m[k] * scale;
    by[k] = ends.y_m[k] * scale;
  }
  BeamEndKernelInput in;
  in.bx = bx.data(), in.by = by.data(), in.beams = k_beams;
  in.x_m = particles.x_m.data(), in.y_m = particles.y_m.data(), in.yaw_rad = particles.yaw_rad.data();
  in.origin_x_m = origin_x_m_, in.origin_y_m = origin_y_m_, in.cells_per_m = cells_per_m_;
  in.cost = cost_.data();
  in.width = static_cast<unsigned>(width_), in.height = static_cast<unsigned>(height_);
  std::vector<float> sums(end - begin);
  beam_end_sums(in, begin, end, sums.data(), path);
  const double inv_k = 1.0 / static_cast<double>(k_beams);
  for (size_t i = begin; i < end; ++i)
    particles.weight[i] *= norm_ * std::exp(-static_cast<double>(sums[i - begin]) * inv_k);
}

}  // namespace floorcue
