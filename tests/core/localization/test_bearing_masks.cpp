#include "core/localization/bearing_masks.hpp"
#include "tests/support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace floorcue {
namespace {

using test::kPi;

// The definition: max over set bins of cos(bin angle - bearing).
float brute_force(const BearingMasks& m, uint64_t mask, double bearing) {
  if (mask == 0) return BearingMasks::kNotVisible;
  double best = -2.0;
  for (int k = 0; k < m.bins(); ++k) {
    if ((mask >> k) & 1U) best = std::max(best, std::cos(m.bin_angle_rad(k) - bearing));
  }
  return static_cast<float>(best);
}

TEST(BearingMasks, BestCosineOfOneVisibleBin) {
  BearingMasks m(2, 1, 36, 3);
  m.set(1, 0, 2, uint64_t{1} << 9);  // class 2 visible from cell (1, 0) at 90 degrees only
  EXPECT_FLOAT_EQ(m.best_cosine(1, 0, 2, kPi / 2), 1.0F);
  EXPECT_NEAR(m.best_cosine(1, 0, 2, kPi / 2 + 0.3), std::cos(0.3), 1e-6);
  EXPECT_NEAR(m.best_cosine(1, 0, 2, -kPi / 2), -1.0, 1e-6);
  EXPECT_EQ(m.best_cosine(1, 0, 1, 0.0), BearingMasks::kNotVisible);
  EXPECT_EQ(m.best_cosine(0, 0, 2, 0.0), BearingMasks::kNotVisible);
  EXPECT_EQ(m.best_cosine(5, 0, 2, 0.0), BearingMasks::kNotVisible);  // off the map
}

TEST(BearingMasks, WrapsAroundBinZero) {
  BearingMasks m(1, 1, 36, 1);
  m.set(0, 0, 0, (uint64_t{1} << 35) | (uint64_t{1} << 2));  // 350 and 20 degrees
  EXPECT_NEAR(m.best_cosine(0, 0, 0, 0.0), std::cos(10 * kPi / 180), 1e-6);
  EXPECT_NEAR(m.best_cosine(0, 0, 0, -0.1), std::cos(10 * kPi / 180 - 0.1), 1e-6);
  EXPECT_NEAR(m.best_cosine(0, 0, 0, 2 * kPi - 0.1), std::cos(10 * kPi / 180 - 0.1), 1e-6);
}

TEST(BearingMasks, AgreesWithTheDefinitionOnRandomMasks) {
  std::mt19937_64 gen(3);
  for (int bins : {1, 8, 36, 63, 64}) {
    BearingMasks m(1, 1, bins, 1);
    const uint64_t all = bins == 64 ? ~uint64_t{0} : (uint64_t{1} << bins) - 1;
    for (int trial = 0; trial < 3000; ++trial) {
      uint64_t mask = gen() & all;
      if (trial % 3 == 0) mask &= gen() & gen();  // sparse masks too
      const double bearing = std::uniform_real_distribution<double>(-7.0, 7.0)(gen);
      m.set(0, 0, 0, mask);
      ASSERT_NEAR(m.best_cosine(0, 0, 0, bearing), brute_force(m, mask, bearing), 1e-6)
          << "bins " << bins << " mask " << mask << " bearing " << bearing;
    }
  }
}

}  // namespace
}  // namespace floorcue
