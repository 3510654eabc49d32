#include "core/localization/pose_estimate.hpp"

#include <array>
#include <cmath>

#include <Eigen/Eigenvalues>

namespace floorcue {

namespace {

void for_blocks(ParallelBlocks* pool, size_t blocks, const std::function<void(size_t)>& fn) {
  if (pool != nullptr) {
    pool->run(blocks, fn);
  } else {
    for (size_t b = 0; b < blocks; ++b) fn(b);
  }
}

}  // namespace

PoseEstimate estimate_pose(const ParticleSet& particles, const EstimateConfig& config, ParallelBlocks* pool) {
  PoseEstimate e;
  const size_t n = particles.size();
  const size_t blocks = block_count(n);
  // Pass 1: sums of w, w x, w y, w cos(yaw), w sin(yaw) per block, added in block order.
  std::vector<std::array<double, 5>> sums(blocks);
  for_blocks(pool, blocks, [&](size_t b) {
    std::array<double, 5> s{};
    for (size_t i = block_begin(b); i < block_end(b, n); ++i) {
      const double w = particles.weight[i];
      s[0] += w;
      s[1] += w * particles.x_m[i];
      s[2] += w * particles.y_m[i];
      s[3] += w * std::cos(particles.yaw_rad[i]);
      s[4] += w * std::sin(particles.yaw_rad[i]);
    }
    sums[b] = s;
  });
  std::array<double, 5> total{};
  for (const auto& s : sums) {
    for (size_t k = 0; k < 5; ++k) total[k] += s[k];
  }
  const double sw = total[0];
  if (!(sw > 0.0)) return e;
  e.pose = {total[1] / sw, total[2] / sw, std::atan2(total[4], total[3])};
  // Pass 2: covariance about the mean, yaw deviations wrapped.
  std::vector<Eigen::Matrix3d> covs(blocks, Eigen::Matrix3d::Zero());
  for_blocks(pool, blocks, [&](size_t b) {
    double xx = 0, xy = 0, xt = 0, yy = 0, yt = 0, tt = 0;
    for (size_t i = block_begin(b); i < block_end(b, n); ++i) {
      const double w = particles.weight[i];
      const double dx = particles.x_m[i] - e.pose.x_m;
      const double dy = particles.y_m[i] - e.pose.y_m;
      const double dt = wrap_angle_near(particles.yaw_rad[i] - e.pose.yaw_rad);
      xx += w * dx * dx;
      xy += w * dx * dy;
      xt += w * dx * dt;
      yy += w * dy * dy;
      yt += w * dy * dt;
      tt += w * dt * dt;
    }
    covs[b] << xx, xy, xt, xy, yy, yt, xt, yt, tt;
  });
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& c : covs) cov += c;
  e.covariance = cov / sw;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> xy(e.covariance.topLeftCorner<2, 2>(), Eigen::EigenvaluesOnly);
  e.xy_std_m = std::sqrt(std::max(0.0, xy.eigenvalues().maxCoeff()));
  e.yaw_std_rad = std::sqrt(std::max(0.0, e.covariance(2, 2)));
  e.converged = e.xy_std_m <= config.converged_xy_std_m && e.yaw_std_rad <= config.converged_yaw_std_rad;
  return e;
}

}  // namespace floorcue
