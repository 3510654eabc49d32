#include "core/localization/cluster_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace floorcue {

namespace {

// Union-find over the occupied bins, smaller index as the root (deterministic labels).
size_t cluster_root(std::vector<size_t>& parent, size_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace

PoseBin pose_bin(const Pose2& pose) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  const double yaw = pose.yaw_rad - kTwoPi * std::floor(pose.yaw_rad / kTwoPi);  // [0, 2 pi)
  const int yaw_bin = std::min(kPoseBinYawCount - 1, static_cast<int>(yaw / kTwoPi * kPoseBinYawCount));
  return {static_cast<int>(std::floor(pose.x_m / kPoseBinXyM)),
          static_cast<int>(std::floor(pose.y_m / kPoseBinXyM)), yaw_bin};
}

PoseEstimate estimate_pose_of_heaviest_cluster(const ParticleSet& particles, const EstimateConfig& config,
                                               ParallelBlocks* pool) {
  PoseEstimate e = estimate_pose(particles, config, pool);
  const size_t n = particles.size();
  if (n == 0) return e;
  std::vector<PoseBin> of(n);
  for (size_t i = 0; i < n; ++i) of[i] = pose_bin(particles.pose(i));
  std::vector<PoseBin> bins = of;
  std::sort(bins.begin(), bins.end());
  bins.erase(std::unique(bins.begin(), bins.end()), bins.end());
  const auto index_of = [&](const PoseBin& b) {
    const auto it = std::lower_bound(bins.begin(), bins.end(), b);
    return it != bins.end() && *it == b ? static_cast<size_t>(it - bins.begin()) : bins.size();
  };
  std::vector<size_t> parent(bins.size());
  std::iota(parent.begin(), parent.end(), size_t{0});
  for (size_t b = 0; b < bins.size(); ++b) {
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dyaw = -1; dyaw <= 1; ++dyaw) {
          const PoseBin nb{bins[b].x + dx, bins[b].y + dy,
                           (bins[b].yaw + dyaw + kPoseBinYawCount) % kPoseBinYawCount};
          const size_t j = index_of(nb);
          if (j == bins.size()) continue;
          const size_t ra = cluster_root(parent, b);
          const size_t rb = cluster_root(parent, j);
          if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
        }
      }
    }
  }
  // Per cluster (by root): total weight, then the heaviest one's weighted mean.
  std::vector<size_t> cluster(n);
  std::vector<double> weight(bins.size(), 0.0);
  for (size_t i = 0; i < n; ++i) {
    cluster[i] = cluster_root(parent, index_of(of[i]));
    weight[cluster[i]] += particles.weight[i];
  }
  const auto heaviest = static_cast<size_t>(std::max_element(weight.begin(), weight.end()) - weight.begin());
  if (!(weight[heaviest] > 0.0)) return e;
  double sx = 0.0, sy = 0.0, sc = 0.0, ss = 0.0;
  for (size_t i = 0; i < n; ++i) {
    if (cluster[i] != heaviest) continue;
    const double w = particles.weight[i];
    sx += w * particles.x_m[i];
    sy += w * particles.y_m[i];
    sc += w * std::cos(particles.yaw_rad[i]);
    ss += w * std::sin(particles.yaw_rad[i]);
  }
  e.pose = {sx / weight[heaviest], sy / weight[heaviest], std::atan2(ss, sc)};
  return e;
}

}  // namespace floorcue
