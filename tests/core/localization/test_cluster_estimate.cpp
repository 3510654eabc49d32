#include "core/localization/cluster_estimate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace floorcue {
namespace {

// `n` particles around `centre`, spread +-0.1 m and +-0.05 rad, each of weight `w`.
void add_cloud(ParticleSet& p, const Pose2& centre, size_t n, double w) {
  for (size_t i = 0; i < n; ++i) {
    const double f = static_cast<double>(i) / static_cast<double>(n) - 0.5;  // [-0.5, 0.5)
    p.x_m.push_back(centre.x_m + 0.2 * f);
    p.y_m.push_back(centre.y_m - 0.2 * f);
    p.yaw_rad.push_back(wrap_angle(centre.yaw_rad + 0.1 * f));
    p.weight.push_back(w);
  }
}

TEST(ClusterEstimate, PicksTheHeavierOfTwoSeparatedCloudsNotTheMeanBetweenThem) {
  ParticleSet p;
  add_cloud(p, {1.25, 1.25, 0.3}, 400, 0.6 / 400);  // 60 % of the weight
  add_cloud(p, {5.25, 1.25, 0.3}, 600, 0.4 / 600);  // more particles, less weight
  const PoseEstimate mean = estimate_pose(p, {});
  EXPECT_NEAR(mean.pose.x_m, 0.6 * 1.25 + 0.4 * 5.25, 1e-3);  // 2.85 m: in neither cloud
  const PoseEstimate e = estimate_pose_of_heaviest_cluster(p, {});
  EXPECT_NEAR(e.pose.x_m, 1.25, 0.01);
  EXPECT_NEAR(e.pose.y_m, 1.25, 0.01);
  EXPECT_NEAR(e.pose.yaw_rad, 0.3, 0.01);
  // The spread (and so "converged") is the whole set's, as nav2's published covariance.
  EXPECT_DOUBLE_EQ(e.xy_std_m, mean.xy_std_m);
  EXPECT_FALSE(e.converged);
  // One cloud: its mean, and converged.
  ParticleSet one;
  add_cloud(one, {1.25, 1.25, 0.3}, 400, 1.0 / 400);
  const PoseEstimate single = estimate_pose_of_heaviest_cluster(one, {});
  EXPECT_NEAR(single.pose.x_m, 1.25, 0.01);
  EXPECT_TRUE(single.converged);
}

TEST(ClusterEstimate, ACloudAcrossABinEdgeOfYawIsOneCluster) {
  // 30 % + 30 % of the weight on either side of a heading, 40 % elsewhere. At pi, nav2's bins
  // (of yaw in (-pi, pi]) are 17 and -18, not neighbours, and it would pick the 40 %; floorcue's
  // bins are of yaw in [0, 2 pi) and wrap, so that neither pi nor 0 splits a cloud.
  for (const double heading : {std::numbers::pi, 0.0}) {
    ParticleSet p;
    add_cloud(p, {1.25, 1.25, wrap_angle(heading - 0.06)}, 300, 0.3 / 300);
    add_cloud(p, {1.25, 1.25, wrap_angle(heading + 0.06)}, 300, 0.3 / 300);
    add_cloud(p, {5.25, 3.25, 1.0}, 400, 0.4 / 400);
    const PoseEstimate e = estimate_pose_of_heaviest_cluster(p, {});
    EXPECT_NEAR(e.pose.x_m, 1.25, 0.01) << heading;
    EXPECT_NEAR(std::abs(wrap_angle(e.pose.yaw_rad - heading)), 0.0, 0.01) << heading;
  }
}

TEST(ClusterEstimate, BinsAreNav2s) {
  EXPECT_EQ(pose_bin({0.49, -0.01, 0.0}), (PoseBin{0, -1, 0}));
  EXPECT_EQ(pose_bin({1.0, 0.5, 10.5 * std::numbers::pi / 180.0}), (PoseBin{2, 1, 1}));
  EXPECT_EQ(pose_bin({0.0, 0.0, -0.01}), (PoseBin{0, 0, 35}));
  EXPECT_EQ(pose_bin({0.0, 0.0, std::numbers::pi}), (PoseBin{0, 0, 18}));
}

}  // namespace
}  // namespace floorcue
