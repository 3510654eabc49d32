#pragma once

#include <Eigen/Core>

#include "core/localization/parallel_blocks.hpp"
#include "core/localization/particle_set.hpp"

namespace floorcue {

// When the filter calls itself converged.
struct EstimateConfig {
  // Converged when the particle cloud is one tight mode: the standard deviation of position
  // along its widest axis (square root of the largest eigenvalue of the x-y covariance) is at
  // most this, metres...
  double converged_xy_std_m = 0.5;
  // ... and the yaw standard deviation (about the circular mean) is at most this, radians.
  double converged_yaw_std_rad = 0.3;
};

// The filter's estimate: weighted mean position, circular mean yaw (atan2 of the weighted
// mean of sin and cos), and the weighted covariance of (x, y, yaw) with yaw deviations
// wrapped about the mean.
struct PoseEstimate {
  Pose2 pose;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  double xy_std_m = 0.0;   // sqrt of the largest eigenvalue of the x-y block
  double yaw_std_rad = 0.0;
  bool converged = false;
};

// Estimate of particles with normalised weights. Partial sums run over fixed blocks of
// particles, so that the result does not depend on how the work is split.
[[nodiscard]] PoseEstimate estimate_pose(const ParticleSet& particles, const EstimateConfig& config,
                                         ParallelBlocks* pool = nullptr);

}  // namespace floorcue
