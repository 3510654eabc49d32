#include "core/localization/motion_model.hpp"
#include "tests/support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace floorcue {
namespace {

using test::kPi;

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

struct Samples {
  std::vector<double> x, y, yaw;
};

template <class Model>
Samples sample_many(const Model& m, const Pose2& start, const Pose2& u, uint64_t seed, int n = 20000) {
  Rng rng(seed);
  Samples s;
  for (int i = 0; i < n; ++i) {
    const Pose2 p = m.sample(start, u, rng);
    s.x.push_back(p.x_m);
    s.y.push_back(p.y_m);
    s.yaw.push_back(wrap_angle(p.yaw_rad - start.yaw_rad));
  }
  return s;
}

TEST(OmniMotionModel, StandingStillAddsNoNoiseEvenWithAFloor) {
  OmniMotionConfig c;
  c.floor = {0.05, 0.05};
  const OmniMotionModel m(c);
  Rng rng(3);
  const Pose2 start{1.0, 2.0, 3.0};
  for (int i = 0; i < 100; ++i) EXPECT_EQ(m.sample(start, {}, rng), start);
}

TEST(OmniMotionModel, StraightDriveGetsHeadingAndLateralNoise) {
  // One metre forward: along ~ N(1, alpha3), strafe ~ N(0, alpha5), rotation ~ N(0, alpha2):
  // the cross-coupled terms the paper's per-component model does not have.
  const OmniMotionModel m({0.01, 0.04, 0.09, 0.0, 0.0225});
  const Samples s = sample_many(m, {0, 0, 0}, {1.0, 0.0, 0.0}, 11);
  EXPECT_NEAR(stats_of(s.x).mean, 1.0, 0.005);
  EXPECT_NEAR(stats_of(s.x).std, 0.3, 0.006);
  EXPECT_NEAR(stats_of(s.y).mean, 0.0, 0.005);
  EXPECT_NEAR(stats_of(s.y).std, 0.15, 0.004);
  EXPECT_NEAR(stats_of(s.yaw).std, 0.2, 0.005);
}

TEST(OmniMotionModel, TurnInPlaceGetsTranslationNoiseFromAlpha4) {
  // 0.5 rad in place: rotation std sqrt(alpha1) * 0.5; along and strafe sqrt(alpha4) * 0.5.
  const OmniMotionModel m({0.04, 0.0, 0.0, 0.01, 0.0});
  const Samples s = sample_many(m, {0, 0, 0}, {0.0, 0.0, 0.5}, 4);
  EXPECT_NEAR(stats_of(s.yaw).mean, 0.5, 0.002);
  EXPECT_NEAR(stats_of(s.yaw).std, 0.1, 0.003);
  EXPECT_NEAR(stats_of(s.x).std, 0.05, 0.0015);
  EXPECT_NEAR(stats_of(s.y).std, 0.05, 0.0015);
}

TEST(OmniMotionModel, NoiseFollowsTheDirectionOfTravel) {
  // Moving sideways (+y in the robot frame): the "along" noise is on y, the strafe on x.
  const OmniMotionModel m({0.0, 0.0, 0.04, 0.0, 0.0});
  const Samples s = sample_many(m, {0, 0, 0}, {0.0, 1.0, 0.0}, 8);
  EXPECT_NEAR(stats_of(s.y).std, 0.2, 0.005);
  EXPECT_NEAR(stats_of(s.x).std, 0.0, 1e-12);
}

TEST(OmniMotionModel, TheFloorAddsToEveryUpdate) {
  // A 1 mm step with zero alphas still gets the floor's std on each component.
  OmniMotionConfig c{0, 0, 0, 0, 0, {0.02, 0.01}};
  const OmniMotionModel m(c);
  const Samples s = sample_many(m, {0, 0, 0}, {0.001, 0.0, 0.0}, 21);
  EXPECT_NEAR(stats_of(s.x).std, 0.02, 0.0006);
  EXPECT_NEAR(stats_of(s.y).std, 0.02, 0.0006);
  EXPECT_NEAR(stats_of(s.yaw).std, 0.01, 0.0003);
}

TEST(OmniMotionModel, TurnAcrossPiGivesSmallWrappedNoise) {
  // Odometry turned from 3.1 to -3.1 rad: an increment of +0.0832 rad, whose noise is
  // sqrt(alpha1) * 0.0832, not sqrt(alpha1) * 6.2.
  const OmniMotionModel m({0.0225, 0, 0, 0, 0});
  const Pose2 u = between({0, 0, 3.1}, {0, 0, -3.1});
  const Samples s = sample_many(m, {0, 0, 3.1}, u, 5);
  EXPECT_NEAR(stats_of(s.yaw).mean, 2 * kPi - 6.2, 0.001);
  EXPECT_NEAR(stats_of(s.yaw).std, 0.15 * (2 * kPi - 6.2), 0.0005);
}

TEST(OmniMotionModel, MovesInTheParticlesOwnFrame) {
  const OmniMotionModel m({0, 0, 0, 0, 0});
  Rng rng(1);
  const Pose2 p = m.sample({2.0, 3.0, kPi / 2}, {1.0, 0.5, 0.1}, rng);  // forward = +y, left = -x
  EXPECT_NEAR(p.x_m, 1.5, 1e-12);
  EXPECT_NEAR(p.y_m, 4.0, 1e-12);
  EXPECT_NEAR(p.yaw_rad, kPi / 2 + 0.1, 1e-12);
}

TEST(PaperOmniMotionModel, NoiseIsProportionalToEachComponentAlone) {
  // One metre forward from (0, 0, 0): x ~ N(1, 0.15^2), no side noise (side motion 0), no
  // heading noise: the weakness issue 17 measured on real odometry.
  const PaperOmniMotionModel m({0.15, 0.15, 0.15});
  const Samples s = sample_many(m, {0, 0, 0}, {1.0, 0.0, 0.0}, 11);
  EXPECT_NEAR(stats_of(s.x).mean, 1.0, 0.005);
  EXPECT_NEAR(stats_of(s.x).std, 0.15, 0.005);
  EXPECT_EQ(stats_of(s.y).std, 0.0);
  EXPECT_EQ(stats_of(s.yaw).std, 0.0);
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
