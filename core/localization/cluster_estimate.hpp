#pragma once

#include <compare>
#include <vector>

#include "core/localization/parallel_blocks.hpp"
#include "core/localization/particle_set.hpp"
#include "core/localization/pose_estimate.hpp"

namespace floorcue {

// The histogram of nav2 AMCL's KLD-sampling and clustering (pf_kdtree: bins of 0.5 m, 0.5 m and
// 10 degrees, fixed in nav2). Yaw bins wrap around: bin 35 neighbours bin 0, which nav2's
// kd-tree leaves as a TODO (it splits a cloud facing +-pi into two clusters).
struct PoseBin {
  int x = 0;
  int y = 0;
  int yaw = 0;  // in [0, kPoseBinYawCount)
  auto operator<=>(const PoseBin&) const = default;
};
inline constexpr double kPoseBinXyM = 0.5;
inline constexpr int kPoseBinYawCount = 36;
[[nodiscard]] PoseBin pose_bin(const Pose2& pose);

// nav2 AMCL's estimate (pf_cluster_stats, getMaxWeightHyp): the particles are clustered into
// connected components of occupied bins (26-neighbourhood), and the pose is the weighted mean of
// the cluster with the highest total weight (circular mean yaw). A belief with two modes then
// gets the heavier one, not a mean between them. The covariance, spreads and `converged` are
// the whole set's (estimate_pose), as nav2 publishes the whole filter's covariance: a belief is
// converged only when all of it is one tight mode.
[[nodiscard]] PoseEstimate estimate_pose_of_heaviest_cluster(const ParticleSet& particles,
                                                             const EstimateConfig& config,
                                                             ParallelBlocks* pool = nullptr);

}  // namespace floorcue
