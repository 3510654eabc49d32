#include "core/localization/motion_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace floorcue {
namespace {

constexpr double kPi = std::numbers::pi;

struct Stats {
  double mean = 0.0;
  double std = 0.0;
};

Stats stats_of(const std::vector<double>& v) {
  Stats s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (double x : v) s.std += (x - s.mean) * (x - s.mean);
  s.std = std::sqrt(s.std / static_cast<double>(v.size() - 1));
  return s;
}

TEST(OmniMotionModel, StandingStillAddsNoNoise) {
  const OmniMotionModel m;
  Rng rng(3);
  const Pose2 start{1.0, 2.0, 3.0};
  for (int i = 0; i < 100; ++i) EXPECT_EQ(m.sample(start, {}, rng), start);
}

TEST(OmniMotionModel, NoiseIsProportionalToEachComponent) {
  // One metre forward from (0, 0, 0): x ~ N(1, 0.15^2), no side noise (side motion 0).
  const OmniMotionModel m({0.15, 0.15, 0.15});
  Rng rng(11);
  std::vector<double> xs, ys, yaws;
  for (int i = 0; i < 20000; ++i) {
    const Pose2 p = m.sample({0, 0, 0}, {1.0, 0.0, 0.0}, rng);
    xs.push_back(p.x_m);
    ys.push_back(p.y_m);
    yaws.push_back(p.yaw_rad);
  }
  EXPECT_NEAR(stats_of(xs).mean, 1.0, 0.005);
  EXPECT_NEAR(stats_of(xs).std, 0.15, 0.005);
  EXPECT_EQ(stats_of(ys).std, 0.0);
  EXPECT_EQ(stats_of(yaws).std, 0.0);
}

TEST(OmniMotionModel, TurnAcrossPiGivesSmallWrappedNoise) {
  // Odometry turned from 3.1 to -3.1 rad: an increment of +0.0832 rad, whose noise is
  // 0.15 * 0.0832, not 0.15 * 6.2.
  const OmniMotionModel m;
  Rng rng(5);
  const Pose2 u = between({0, 0, 3.1}, {0, 0, -3.1});
  std::vector<double> dyaw;
  for (int i = 0; i < 20000; ++i) dyaw.push_back(wrap_angle(m.sample({0, 0, 3.1}, u, rng).yaw_rad - 3.1));
  EXPECT_NEAR(stats_of(dyaw).mean, 2 * kPi - 6.2, 0.001);
  EXPECT_NEAR(stats_of(dyaw).std, 0.15 * (2 * kPi - 6.2), 0.0005);
}

TEST(OmniMotionModel, MovesInTheParticlesOwnFrame) {
  const OmniMotionModel m({0, 0, 0});
  Rng rng(1);
  const Pose2 p = m.sample({2.0, 3.0, kPi / 2}, {1.0, 0.5, 0.1}, rng);  // forward = +y, left = -x
  EXPECT_NEAR(p.x_m, 1.5, 1e-12);
  EXPECT_NEAR(p.y_m, 4.0, 1e-12);
  EXPECT_NEAR(p.yaw_rad, kPi / 2 + 0.1, 1e-12);
}

TEST(DiffDriveMotionModel, WithoutNoiseFollowsTheIncrement) {
  const DiffDriveMotionModel m({0, 0, 0, 0});
  Rng rng(1);
  const Pose2 start{1.0, 1.0, 3.0};
  const Pose2 u{0.3, 0.1, -0.4};
  const Pose2 p = m.sample(start, u, rng);
  const Pose2 expected = compose(start, u);
  EXPECT_NEAR(p.x_m, expected.x_m, 1e-12);
  EXPECT_NEAR(p.y_m, expected.y_m, 1e-12);
  EXPECT_NEAR(wrap_angle(p.yaw_rad - expected.yaw_rad), 0.0, 1e-12);
}

TEST(DiffDriveMotionModel, BackwardMotionIsNotATurnByPi) {
  // 0.5 m straight back: the rotation noise comes from alpha2 * trans^2 only.
  const DiffDriveMotionModel m({0.2, 0.2, 0.2, 0.2});
  Rng rng(9);
  std::vector<double> yaws;
  for (int i = 0; i < 20000; ++i) yaws.push_back(wrap_angle(m.sample({0, 0, 0}, {-0.5, 0, 0}, rng).yaw_rad));
  // rot1 = pi (noise from the backward-corrected 0), rot2 = -pi: std = sqrt(2 * 0.2 * 0.25).
  EXPECT_NEAR(stats_of(yaws).mean, 0.0, 0.01);
  EXPECT_NEAR(stats_of(yaws).std, std::sqrt(2 * 0.2 * 0.25), 0.01);
}

TEST(Rng, SameSeedSameNumbersAndStreamsDiffer) {
  Rng a(7), b(7);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a.next_u64(), b.next_u64());
  Rng s1 = Rng::for_stream(7, 2, 0, 0);
  Rng s2 = Rng::for_stream(7, 2, 0, 1);
  EXPECT_NE(s1.next_u64(), s2.next_u64());
  Rng n(1);
  std::vector<double> v;
  for (int i = 0; i < 40000; ++i) v.push_back(n.normal());
  EXPECT_NEAR(stats_of(v).mean, 0.0, 0.02);
  EXPECT_NEAR(stats_of(v).std, 1.0, 0.02);
}

}  // namespace
}  // namespace floorcue
