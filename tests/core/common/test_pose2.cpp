#include "core/common/pose2.hpp"
#include "tests/support/test_support.hpp"

#include <gtest/gtest.h>

namespace floorcue {
namespace {

using test::kPi;

TEST(WrapAngle, MapsIntoMinusPiToPi) {
  EXPECT_DOUBLE_EQ(wrap_angle(0.5), 0.5);
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);  // (-pi, pi]
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(-7.0), -7.0 + 2 * kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(100.0), 100.0 - 32 * kPi, 1e-12);
  EXPECT_NEAR(wrap_angle_near(3.0 + 3.0), 6.0 - 2 * kPi, 1e-12);
}

TEST(Between, OdometryIncrementAcrossPlusMinusPiIsSmall) {
  // Heading 3.1 rad, then -3.1 rad: the robot turned left by 2 pi - 6.2 = 0.0832 rad.
  const Pose2 a{1.0, 2.0, 3.1};
  const Pose2 b{1.0, 2.0, -3.1};
  const Pose2 u = between(a, b);
  EXPECT_NEAR(u.yaw_rad, 2 * kPi - 6.2, 1e-12);
  EXPECT_NEAR(u.x_m, 0.0, 1e-12);
  // And the other way round.
  EXPECT_NEAR(between(b, a).yaw_rad, -(2 * kPi - 6.2), 1e-12);
}

TEST(Between, IsInTheFrameOfTheFirstPose) {
  // Facing +y (yaw pi/2), moving from (0,0) to (0,1) is one metre forward.
  const Pose2 u = between({0, 0, kPi / 2}, {0, 1, kPi / 2});
  EXPECT_NEAR(u.x_m, 1.0, 1e-12);
  EXPECT_NEAR(u.y_m, 0.0, 1e-12);
  // Moving to (-1, 0) is one metre to the left.
  const Pose2 v = between({0, 0, kPi / 2}, {-1, 0, kPi / 2});
  EXPECT_NEAR(v.x_m, 0.0, 1e-12);
  EXPECT_NEAR(v.y_m, 1.0, 1e-12);
}

TEST(Compose, InverseAndBetweenAgree) {
  const Pose2 a{1.5, -2.0, 2.9};
  const Pose2 b{-0.3, 4.0, -2.8};
  const Pose2 c = compose(a, between(a, b));
  EXPECT_NEAR(c.x_m, b.x_m, 1e-12);
  EXPECT_NEAR(c.y_m, b.y_m, 1e-12);
  EXPECT_NEAR(wrap_angle(c.yaw_rad - b.yaw_rad), 0.0, 1e-12);
  const Pose2 id = compose(a, inverse(a));
  EXPECT_NEAR(id.x_m, 0.0, 1e-12);
  EXPECT_NEAR(id.y_m, 0.0, 1e-12);
  EXPECT_NEAR(id.yaw_rad, 0.0, 1e-12);
}

}  // namespace
}  // namespace floorcue
