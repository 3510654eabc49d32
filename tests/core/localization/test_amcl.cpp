// nav2 AMCL's pieces of method amcl: KLD-sampling's count (pf_resample_limit), the resampler
// with random injection (pf_update_resample) and w_slow / w_fast (pf_update_sensor).
#include "core/localization/amcl.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/localization/cluster_estimate.hpp"

namespace floorcue {
namespace {

TEST(AmclKldLimit, IsNav2sFormulaWithPfZAsTheQuantile) {
  // ceil((k - 1) / (2 * 0.05) * (1 - b + sqrt(b) * 0.99)^3), b = 2 / (9 (k - 1)), by hand:
  //   k = 2:   b = 0.222222, x = 1 - 0.222222 + 0.471405 * 0.99 = 1.244469, 10 * x^3 = 19.27 -> 20
  //   k = 10:  b = 0.024691, x = 1 - 0.024691 + 0.157135 * 0.99 = 1.130873, 90 * x^3 = 130.16 -> 131
  //   k = 100: b = 0.002245, x = 1 - 0.002245 + 0.047379 * 0.99 = 1.044660, 990 * x^3 = 1128.65 -> 1129
  constexpr size_t kNoClamp = 1000000;
  EXPECT_EQ(amcl_kld_limit(2, 0.05, 0.99, 1, kNoClamp), 20U);
  EXPECT_EQ(amcl_kld_limit(10, 0.05, 0.99, 1, kNoClamp), 131U);
  EXPECT_EQ(amcl_kld_limit(100, 0.05, 0.99, 1, kNoClamp), 1129U);
  // With the quantile Fox's formula means (2.326 for delta = 0.01) k = 100 would want 1,347.
  EXPECT_EQ(amcl_kld_limit(100, 0.05, 2.326, 1, kNoClamp), 1347U);
  // Clamped to [min_particles, max_particles]; one bin (or none) asks for the most, as nav2.
  EXPECT_EQ(amcl_kld_limit(10, 0.05, 0.99, 500, 5000), 500U);
  EXPECT_EQ(amcl_kld_limit(100, 0.05, 0.99, 500, 5000), 1129U);
  EXPECT_EQ(amcl_kld_limit(1000, 0.05, 0.99, 500, 5000), 5000U);
  EXPECT_EQ(amcl_kld_limit(1, 0.05, 0.99, 500, 5000), 5000U);
  EXPECT_EQ(amcl_kld_limit(0, 0.05, 0.99, 500, 5000), 5000U);
}

// n particles, weights uniform, cycling over `poses`.
ParticleSet amcl_cloud(size_t n, const std::vector<Pose2>& poses) {
  ParticleSet p;
  p.resize(n);
  for (size_t i = 0; i < n; ++i) p.set_pose(i, poses[i % poses.size()]);
  return p;
}

CellSampler amcl_free_cells() {
  static const OccupancyGrid grid(100, 100, 0.1, {0.0, 0.0}, 0);  // 10 m x 10 m, all free
  return CellSampler::free_cells(grid);
}

TEST(AmclResample, StopsOnceTheCountExceedsTheLimitOfTheBinsSeen) {
  const CellSampler uniform = amcl_free_cells();
  const AmclResampleLimits limits{500, 5000, 0.05, 0.99};
  Rng rng(7);
  ParticleSet out;
  // Two bins: the limit is min_particles from the second bin on, and nav2's loop stops at the
  // first count above it.
  const ParticleSet two = amcl_cloud(3000, {{1.1, 1.1, 0.05}, {3.1, 3.1, 0.05}});
  EXPECT_EQ(amcl_resample(two, limits, 0.0, uniform, rng, out), 0U);
  EXPECT_EQ(out.size(), 501U);
  EXPECT_DOUBLE_EQ(out.weight[0], 1.0 / 501.0);
  // Spread over the whole 10 m x 10 m: so many bins that it keeps max_particles.
  ParticleSet spread;
  init_from_sampler(spread, 3000, uniform, rng);
  (void)amcl_resample(spread, limits, 0.0, uniform, rng, out);
  EXPECT_EQ(out.size(), 5000U);
  // One bin: nav2 asks for max_particles while k <= 1.
  (void)amcl_resample(amcl_cloud(100, {{1.1, 1.1, 0.05}}), limits, 0.0, uniform, rng, out);
  EXPECT_EQ(out.size(), 5000U);
}

TEST(AmclResample, DrawsByWeightAndStaysWithinMinAndMax) {
  const CellSampler uniform = amcl_free_cells();
  Rng rng(3);
  ParticleSet in = amcl_cloud(1000, {{1.1, 1.1, 0.05}, {3.1, 3.1, 0.05}, {5.1, 5.1, 0.05}});
  for (size_t i = 0; i < in.size(); ++i) in.weight[i] = i % 3 == 2 ? 0.0 : 1.0 / 667.0;  // the third never
  for (size_t min : {size_t{1}, size_t{200}, size_t{900}}) {
    ParticleSet out;
    (void)amcl_resample(in, {min, 1000, 0.05, 0.99}, 0.0, uniform, rng, out);
    EXPECT_GE(out.size(), min);
    EXPECT_LE(out.size(), 1000U);
    for (size_t i = 0; i < out.size(); ++i) ASSERT_LT(out.x_m[i], 4.0) << "drawn with weight 0";
  }
}

TEST(AmclRecovery, InjectsMaxOfZeroAndOneMinusWFastOverWSlowAfterALikelihoodDrop) {
  // Tracking at w_avg = 1, then the robot is kidnapped: w_avg falls to 0.1. By hand:
  //   w_slow = 1 + 0.001 (0.1 - 1) = 0.9991, w_fast = 1 + 0.1 (0.1 - 1) = 0.91,
  //   1 - w_fast / w_slow = 1 - 0.91 / 0.9991 = 0.0891803.
  AmclRecovery recovery(0.001, 0.1);
  for (int i = 0; i < 20; ++i) recovery.update(1.0);
  EXPECT_DOUBLE_EQ(recovery.injection_probability(), 0.0);
  recovery.update(0.1);
  EXPECT_NEAR(recovery.w_slow(), 0.9991, 1e-12);
  EXPECT_NEAR(recovery.w_fast(), 0.91, 1e-12);
  EXPECT_NEAR(recovery.injection_probability(), 0.0891803, 1e-7);
  // Each resampled particle is drawn uniformly with that probability: Binomial(10000, 0.0892),
  // mean 891.8, standard deviation 28.5; 5 of them either side.
  const CellSampler uniform = amcl_free_cells();
  Rng rng(11);
  ParticleSet out;
  const size_t injected =
      amcl_resample(amcl_cloud(10000, {{1.1, 1.1, 0.05}, {1.6, 1.1, 0.05}}), {10000, 10000, 0.05, 0.99},
                    recovery.injection_probability(), uniform, rng, out);
  EXPECT_GT(injected, 750U);
  EXPECT_LT(injected, 1035U);
  // Then both averages restart (nav2), and the next observation sets them again.
  recovery.after_resampling();
  EXPECT_DOUBLE_EQ(recovery.w_slow(), 0.0);
  recovery.update(0.1);
  EXPECT_DOUBLE_EQ(recovery.injection_probability(), 0.0);
  // A recovering likelihood never injects: w_fast above w_slow.
  recovery.update(1.0);
  EXPECT_DOUBLE_EQ(recovery.injection_probability(), 0.0);
}

TEST(AmclRecovery, Nav2sDefaultsNeverInject) {
  // recovery_alpha_slow = recovery_alpha_fast = 0: both averages stay at the first w_avg.
  const AmclConfig defaults;
  AmclRecovery recovery(defaults.recovery_alpha_slow, defaults.recovery_alpha_fast);
  for (int i = 0; i < 20; ++i) recovery.update(1.0);
  recovery.update(0.001);
  EXPECT_DOUBLE_EQ(recovery.injection_probability(), 0.0);
  Rng rng(5);
  ParticleSet out;
  EXPECT_EQ(amcl_resample(amcl_cloud(2000, {{1.1, 1.1, 0.05}, {1.6, 1.1, 0.05}}), {2000, 2000, 0.05, 0.99},
                          recovery.injection_probability(), amcl_free_cells(), rng, out),
            0U);
}

TEST(AmclConfig, UpdatesAfterUpdateMinDAlongAnOdomAxisOrUpdateMinA) {
  // update_min_d 0.25 m, update_min_a 0.2 rad.
  const AmclConfig c;
  EXPECT_FALSE(c.moved_enough({1.0, 1.0, 0.0}, {1.2, 1.2, 0.1}));  // 0.28 m diagonally: not yet (nav2)
  EXPECT_TRUE(c.moved_enough({1.0, 1.0, 0.0}, {1.26, 1.0, 0.0}));
  EXPECT_TRUE(c.moved_enough({1.0, 1.0, 0.0}, {1.0, 0.74, 0.0}));
  EXPECT_TRUE(c.moved_enough({1.0, 1.0, 3.1}, {1.0, 1.0, -2.9}));   // 0.28 rad across +-pi
  EXPECT_FALSE(c.moved_enough({1.0, 1.0, 3.1}, {1.0, 1.0, -3.1}));  // 0.08 rad
}

}  // namespace
}  // namespace floorcue
