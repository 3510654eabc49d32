// The success and ATE metrics of the paper's Sec. IV-B on hand-made trajectories.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/eval/metrics.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

using test::kPi;

// Ground truth standing still at the origin from 0 to 100 s, one record per second.
std::vector<GroundTruthRecord> still_truth(Pose2 pose = {}) {
  std::vector<GroundTruthRecord> gt;
  for (int t = 0; t <= 100; ++t) gt.push_back({static_cast<double>(t), pose});
  return gt;
}

const TimeSpan kSpan{0.0, 100.0};

// An estimate every 0.1 s from `from_s` on, at `good` when the time is in a converged
// interval and at `bad` otherwise.
std::vector<StampedPose> estimates(double from_s, const Pose2& good, const Pose2& bad = {5, 5, 0},
                                   double bad_from_s = 1e9, double bad_until_s = 1e9) {
  std::vector<StampedPose> out;
  for (int i = static_cast<int>(std::lround(from_s * 10)); i < 1000; ++i) {
    const double t = i / 10.0;
    out.push_back({t, t >= bad_from_s && t < bad_until_s ? bad : good});
  }
  return out;
}

TEST(InterpolateGroundTruth, IsLinearAndTurnsAlongTheShorterArc) {
  const std::vector<GroundTruthRecord> gt = {{0.0, {0, 0, kPi - 0.1}}, {2.0, {2, 4, -kPi + 0.1}}};
  const auto p = interpolate_ground_truth(gt, 1.0);
  ASSERT_TRUE(p);
  EXPECT_DOUBLE_EQ(p->x_m, 1.0);
  EXPECT_DOUBLE_EQ(p->y_m, 2.0);
  EXPECT_NEAR(std::abs(p->yaw_rad), kPi, 1e-12);  // through pi, not through 0
  EXPECT_FALSE(interpolate_ground_truth(gt, -0.1));
  EXPECT_FALSE(interpolate_ground_truth(gt, 2.1));
  EXPECT_FALSE(interpolate_ground_truth({}, 0.0));
}

TEST(EvaluateTrajectory, PerfectEstimateSucceedsWithZeroError) {
  const RunMetrics m = evaluate_trajectory(estimates(0.0, {}), still_truth(), kSpan);
  EXPECT_TRUE(m.success);
  ASSERT_TRUE(m.convergence_s && m.ate_m && m.ate_rad);
  EXPECT_DOUBLE_EQ(*m.convergence_s, 0.0);
  EXPECT_DOUBLE_EQ(*m.ate_m, 0.0);
  EXPECT_DOUBLE_EQ(*m.ate_rad, 0.0);
  EXPECT_EQ(m.estimates, 1000U);
  ASSERT_TRUE(m.truth_at_convergence);
  EXPECT_EQ(*m.truth_at_convergence, Pose2{});
}

TEST(EvaluateTrajectory, ConvergenceRadiusIsInclusive) {
  const Pose2 truth{1.0, 2.0, 0.0};
  RunMetrics m = evaluate_trajectory(estimates(0.0, {1.3, 2.0, 0.0}), still_truth(truth), kSpan);
  EXPECT_TRUE(m.success);
  ASSERT_TRUE(m.ate_m);
  EXPECT_NEAR(*m.ate_m, 0.3, 1e-12);
  m = evaluate_trajectory(estimates(0.0, {1.3001, 2.0, 0.0}), still_truth(truth), kSpan);
  EXPECT_FALSE(m.success);
  EXPECT_FALSE(m.convergence_s);
  EXPECT_FALSE(m.ate_m);
}

TEST(EvaluateTrajectory, YawThresholdIsInclusiveAndConfigurable) {
  EXPECT_TRUE(evaluate_trajectory(estimates(0.0, {0, 0, kPi / 4}), still_truth(), kSpan).success);
  EXPECT_FALSE(
      evaluate_trajectory(estimates(0.0, {0, 0, kPi / 4 + 1e-4}), still_truth(), kSpan).convergence_s);
  MetricsConfig strict;
  strict.max_yaw_error_rad = 0.1;
  strict.max_translation_error_m = 0.05;
  EXPECT_FALSE(evaluate_trajectory(estimates(0.0, {0, 0, 0.2}), still_truth(), kSpan, strict).convergence_s);
  EXPECT_FALSE(evaluate_trajectory(estimates(0.0, {0.1, 0, 0}), still_truth(), kSpan, strict).convergence_s);
}

TEST(EvaluateTrajectory, YawErrorWrapsAroundPi) {
  const RunMetrics m =
      evaluate_trajectory(estimates(0.0, {0, 0, kPi - 0.1}), still_truth({0, 0, -kPi + 0.1}), kSpan);
  EXPECT_TRUE(m.success);
  ASSERT_TRUE(m.ate_rad);
  EXPECT_NEAR(*m.ate_rad, 0.2, 1e-9);
}

TEST(EvaluateTrajectory, DivergingForExactlyOnePercentStillSucceeds) {
  // Converged at 0 s; lost for [50, 51): 1 s of 100 s.
  RunMetrics m = evaluate_trajectory(estimates(0.0, {}, {5, 5, 0}, 50.0, 51.0), still_truth(), kSpan);
  EXPECT_NEAR(m.diverged_fraction, 0.01, 1e-9);
  EXPECT_TRUE(m.success);
  // Lost for [50, 51.1): 1.1% of the time.
  m = evaluate_trajectory(estimates(0.0, {}, {5, 5, 0}, 50.0, 51.1), still_truth(), kSpan);
  EXPECT_NEAR(m.diverged_fraction, 0.011, 1e-9);
  EXPECT_FALSE(m.success);
  ASSERT_TRUE(m.convergence_s);  // it did converge, and has an ATE
  EXPECT_TRUE(m.ate_m);
}

TEST(EvaluateTrajectory, DivergedShareIsOfTheTimeAfterConvergence) {
  // Converged at 50 s; lost for [60, 60.5): 0.5 s of the 50 s after t_c = 1%.
  RunMetrics m = evaluate_trajectory(estimates(50.0, {}, {5, 5, 0}, 60.0, 60.5), still_truth(), kSpan);
  EXPECT_NEAR(m.diverged_fraction, 0.01, 1e-9);
  EXPECT_TRUE(m.success);
  m = evaluate_trajectory(estimates(50.0, {}, {5, 5, 0}, 60.0, 60.6), still_truth(), kSpan);
  EXPECT_FALSE(m.success);
}

TEST(EvaluateTrajectory, LastEstimateHoldsUntilTheEndOfTheLog) {
  // Converged from 0 s, the last estimate (at 10 s) is wrong and holds until 100 s.
  std::vector<StampedPose> est;
  for (int i = 0; i < 100; ++i) est.push_back({i / 10.0, {}});
  est.push_back({10.0, {5, 5, 0}});
  const RunMetrics m = evaluate_trajectory(est, still_truth(), kSpan);
  EXPECT_NEAR(m.diverged_fraction, 0.9, 1e-9);
  EXPECT_FALSE(m.success);
}

TEST(EvaluateTrajectory, ConvergingAfterNinetyFivePercentFails) {
  RunMetrics m = evaluate_trajectory(estimates(95.0, {}), still_truth(), kSpan);
  EXPECT_TRUE(m.success);  // exactly at 95%: in time
  m = evaluate_trajectory(estimates(95.1, {}), still_truth(), kSpan);
  EXPECT_FALSE(m.success);
  ASSERT_TRUE(m.convergence_s);
  EXPECT_NEAR(*m.convergence_s, 95.1, 1e-9);
}

TEST(EvaluateTrajectory, ConvergenceTimeCountsFromTheStartOfTheLog) {
  const std::vector<GroundTruthRecord> gt = {{10.0, {}}, {110.0, {}}};
  const RunMetrics m = evaluate_trajectory({{10.0, {3, 0, 0}}, {30.0, {0.1, 0, 0}}}, gt, {10.0, 110.0});
  ASSERT_TRUE(m.convergence_s);
  EXPECT_DOUBLE_EQ(*m.convergence_s, 20.0);
  EXPECT_TRUE(m.success);
  ASSERT_TRUE(m.ate_m);
  EXPECT_NEAR(*m.ate_m, 0.1, 1e-12);  // only estimates from t_c on
  EXPECT_EQ(m.estimates, 2U);
}

TEST(EvaluateTrajectory, AteIsRmseAndMeanAbsoluteYaw) {
  const std::vector<StampedPose> est = {{0.0, {0.1, 0, 0.1}}, {50.0, {0, 0.2, -0.3}}};
  const RunMetrics m = evaluate_trajectory(est, still_truth(), kSpan);
  ASSERT_TRUE(m.ate_m && m.ate_rad);
  EXPECT_NEAR(*m.ate_m, std::sqrt((0.01 + 0.04) / 2), 1e-12);
  EXPECT_NEAR(*m.ate_rad, 0.2, 1e-12);
}

TEST(EvaluateTrajectory, EstimatesOutsideTheGroundTruthAreIgnored) {
  const std::vector<GroundTruthRecord> gt = {{10.0, {}}, {90.0, {}}};
  const std::vector<StampedPose> est = {{5.0, {}}, {20.0, {}}, {95.0, {9, 9, 0}}};
  const RunMetrics m = evaluate_trajectory(est, gt, kSpan);
  EXPECT_EQ(m.estimates, 1U);
  ASSERT_TRUE(m.convergence_s);
  EXPECT_DOUBLE_EQ(*m.convergence_s, 20.0);
  EXPECT_TRUE(m.success);
}

TEST(EvaluateTrajectory, EmptyEstimateIsNoSuccessNoConvergenceNoAte) {
  const RunMetrics m = evaluate_trajectory({}, still_truth(), kSpan);
  EXPECT_FALSE(m.success);
  EXPECT_FALSE(m.convergence_s);
  EXPECT_FALSE(m.ate_m);
  EXPECT_FALSE(m.ate_rad);
  EXPECT_FALSE(m.truth_at_convergence);
  EXPECT_EQ(m.estimates, 0U);
}

}  // namespace
}  // namespace floorcue
