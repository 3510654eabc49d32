#include "core/localization/resampling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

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

}  // namespace
}  // namespace floorcue
