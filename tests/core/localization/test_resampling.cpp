#include "core/localization/resampling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/localization/particle_set.hpp"

namespace floorcue {
namespace {

std::vector<size_t> counts(const std::vector<size_t>& idx, size_t n) {
  std::vector<size_t> c(n, 0);
  for (size_t i : idx) ++c[i];
  return c;
}

TEST(LowVarianceResample, ReproducesAKnownDistributionExactly) {
  // With N * w_i integral, systematic resampling draws exactly N * w_i copies of each.
  const std::vector<double> w = {0.5, 0.25, 0.125, 0.125, 0.0};
  for (uint64_t seed = 1; seed < 50; ++seed) {
    Rng rng(seed);
    EXPECT_EQ(counts(low_variance_resample(w, 8, rng), w.size()), (std::vector<size_t>{4, 2, 1, 1, 0}));
  }
}

TEST(LowVarianceResample, EachCountIsTheFloorOrCeilingOfItsShare) {
  std::mt19937_64 gen(5);
  std::vector<double> w(1000);
  for (double& x : w) x = std::exponential_distribution<double>(1.0)(gen);
  (void)normalize_weights(w);
  Rng rng(9);
  const size_t n = 777;
  const auto c = counts(low_variance_resample(w, n, rng), w.size());
  for (size_t i = 0; i < w.size(); ++i) {
    const double share = static_cast<double>(n) * w[i];
    EXPECT_GE(static_cast<double>(c[i]), std::floor(share) - 1e-9) << i;
    EXPECT_LE(static_cast<double>(c[i]), std::ceil(share) + 1e-9) << i;
  }
}

TEST(LowVarianceResample, NeverReadsPastTheLastWeight) {
  // Weights that sum to a little less than 1 (rounding): the walk must stop at the end.
  const std::vector<double> w = {0.3, 0.3, 0.3999999};
  Rng rng(2);
  for (int trial = 0; trial < 100; ++trial) {
    for (size_t i : low_variance_resample(w, 1000, rng)) ASSERT_LT(i, w.size());
  }
}

TEST(EffectiveSampleSize, IsNForUniformAndOneForADegenerateSet) {
  EXPECT_DOUBLE_EQ(effective_sample_size(std::vector<double>(10, 0.1)), 10.0);
  EXPECT_DOUBLE_EQ(effective_sample_size({0.0, 1.0, 0.0}), 1.0);
  std::vector<double> w = {1.0, 3.0};
  EXPECT_DOUBLE_EQ(normalize_weights(w), 4.0);
  EXPECT_DOUBLE_EQ(effective_sample_size(w), 1.0 / (0.0625 + 0.5625));
}

TEST(KldSampleBound, IsFoxsBoundAtSeveralBinCounts) {
  // docs/localizer.md: ceil((k-1)/(2 eps) (1 - 2/(9(k-1)) + sqrt(2/(9(k-1))) z)^3), evaluated
  // with python3 at eps = 0.05, z = 2.326. The Wilson-Hilferty cube approximates the chi-square
  // 0.99 quantile over 2 eps (tables: 66.35, 113.45, 216.66, 1346.4 for k = 2, 4, 10, 100);
  // without the cube the bound would be 19, 47, 121, 1097, 10335 at k = 2, 4, 10, 100, 1000.
  EXPECT_EQ(kld_sample_bound(2, 0.05, 2.326), 66U);      // 65.840
  EXPECT_EQ(kld_sample_bound(4, 0.05, 2.326), 114U);     // 113.670
  EXPECT_EQ(kld_sample_bound(10, 0.05, 2.326), 217U);    // 216.940
  EXPECT_EQ(kld_sample_bound(100, 0.05, 2.326), 1347U);  // 1346.490
  EXPECT_EQ(kld_sample_bound(1000, 0.05, 2.326), 11060U);
  EXPECT_EQ(kld_sample_bound(5000, 0.05, 2.326), 52346U);
  EXPECT_EQ(kld_sample_bound(100, 0.01, 2.326), 6733U);  // five times the particles at eps / 5
}

TEST(KldSampleBound, GrowsWithTheOccupiedBinsAsFoxsBound) {
  EXPECT_EQ(kld_sample_bound(0, 0.05, 2.326), 0U);
  EXPECT_EQ(kld_sample_bound(1, 0.05, 2.326), 0U);
  size_t last = 0;
  for (size_t k = 2; k < 5000; k += 97) {
    const size_t n = kld_sample_bound(k, 0.05, 2.326);
    EXPECT_GT(n, last);
    last = n;
    // For many bins the bound tends to the chi-square quantile over 2 epsilon: about
    // (k - 1) / (2 epsilon), and never below it for z > 0.
    EXPECT_GE(static_cast<double>(n), (k - 1) / 0.1);
  }
  // A tighter bound needs more particles.
  EXPECT_GT(kld_sample_bound(100, 0.01, 2.326), kld_sample_bound(100, 0.05, 2.326));
}

ParticleSet particles_at(const std::vector<Pose2>& poses) {
  ParticleSet p;
  p.resize(poses.size());
  for (size_t i = 0; i < poses.size(); ++i) p.set_pose(i, poses[i]);
  p.set_uniform_weights();
  return p;
}

TEST(KldResample, FewParticlesForATightBeliefManyForASpreadOne) {
  KldConfig c;
  c.enabled = true;
  c.min_particles = 100;
  Rng rng(3);
  // Everything within one 0.5 m x 10 degree bin: the minimum.
  std::vector<Pose2> tight;
  for (int i = 0; i < 5000; ++i) tight.push_back({1.1 + 0.0001 * (i % 100), 2.2, 0.01});
  EXPECT_EQ(kld_resample(particles_at(tight), c, 5000, rng).size(), 100U);
  // Spread over 20 m x 20 m and every heading: the maximum.
  std::vector<Pose2> spread;
  Rng u(9);
  for (int i = 0; i < 5000; ++i) spread.push_back({u.uniform(0, 20), u.uniform(0, 20), u.uniform(-3.1, 3.1)});
  EXPECT_EQ(kld_resample(particles_at(spread), c, 5000, rng).size(), 5000U);
  // In between, the bound of the bins the draws occupied.
  std::vector<Pose2> four_bins;
  for (int i = 0; i < 4000; ++i) four_bins.push_back({0.25 + 0.5 * (i % 4), 0.25, 0.05});
  c.min_particles = 10;  // drawing stops once the count reaches the bound of the bins seen so far
  EXPECT_EQ(kld_resample(particles_at(four_bins), c, 5000, rng).size(), 114U);  // Fox's bound at k = 4
}

TEST(KldResample, DrawsByWeight) {
  KldConfig c;
  c.enabled = true;
  c.min_particles = 20000;
  ParticleSet p = particles_at({{0, 0, 0}, {5, 5, 1}, {9, 9, 2}});
  p.weight = {0.7, 0.2, 0.1};
  Rng rng(4);
  const std::vector<size_t> n = counts(kld_resample(p, c, 20000, rng), 3);
  EXPECT_NEAR(n[0] / 20000.0, 0.7, 0.015);
  EXPECT_NEAR(n[1] / 20000.0, 0.2, 0.015);
  EXPECT_NEAR(n[2] / 20000.0, 0.1, 0.015);
}

}  // namespace
}  // namespace floorcue
