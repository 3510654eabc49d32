#include "core/localization/pose_estimate.hpp"
#include "core/localization/random.hpp"
#include "tests/support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace floorcue {
namespace {

using test::kPi;

ParticleSet two(const Pose2& a, const Pose2& b, double wa = 0.5) {
  ParticleSet p;
  p.resize(2);
  p.set_pose(0, a);
  p.set_pose(1, b);
  p.weight = {wa, 1.0 - wa};
  return p;
}

TEST(PoseEstimate, YawIsTheCircularMeanAcrossPi) {
  const PoseEstimate e = estimate_pose(two({0, 0, 3.0}, {2, 0, -3.0}), {});
  EXPECT_NEAR(std::abs(e.pose.yaw_rad), kPi, 1e-12);  // not 0, the arithmetic mean
  EXPECT_NEAR(e.pose.x_m, 1.0, 1e-12);
  EXPECT_NEAR(e.yaw_std_rad, kPi - 3.0, 1e-9);
}

TEST(PoseEstimate, WeightedMeanAndCovariance) {
  const PoseEstimate e = estimate_pose(two({0, 0, 0.0}, {4, 0, 0.0}, 0.75), {});
  EXPECT_NEAR(e.pose.x_m, 1.0, 1e-12);
  // var x = 0.75 * 1 + 0.25 * 9 = 3.
  EXPECT_NEAR(e.covariance(0, 0), 3.0, 1e-12);
  EXPECT_NEAR(e.covariance(1, 1), 0.0, 1e-12);
  EXPECT_NEAR(e.xy_std_m, std::sqrt(3.0), 1e-12);
}

TEST(PoseEstimate, ConvergedWhenTightInPositionAndYaw) {
  EstimateConfig c;
  c.converged_xy_std_m = 0.5;
  c.converged_yaw_std_rad = 0.3;
  EXPECT_TRUE(estimate_pose(two({0, 0, 0.1}, {0.9, 0, -0.1}), c).converged);   // std 0.45 m, 0.1 rad
  EXPECT_FALSE(estimate_pose(two({0, 0, 0.1}, {1.1, 0, -0.1}), c).converged);  // 0.55 m
  EXPECT_FALSE(estimate_pose(two({0, 0, 0.4}, {0.1, 0, -0.4}), c).converged);  // 0.4 rad
}

TEST(PoseEstimate, SameResultOnAnyThreadCount) {
  ParticleSet p;
  p.resize(5000);
  Rng rng(3);
  for (size_t i = 0; i < p.size(); ++i) {
    p.set_pose(i, {rng.normal(), rng.normal(), wrap_angle(rng.normal())});
    p.weight[i] = rng.uniform();
  }
  ParallelBlocks pool(3);
  const PoseEstimate a = estimate_pose(p, {});
  const PoseEstimate b = estimate_pose(p, {}, &pool);
  EXPECT_EQ(a.pose, b.pose);
  EXPECT_EQ(a.covariance, b.covariance);
}

}  // namespace
}  // namespace floorcue
