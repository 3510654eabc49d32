#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

namespace floorcue {

// Most bearing bins a visibility map can have (two 64-bit words per mask).
inline constexpr int kMaxVisibilityBins = 128;

// A set of bearing bins: bit k = bin k, which points at world angle 2 pi k / bins.
struct BinMask {
  uint64_t lo = 0;  // bins 0..63
  uint64_t hi = 0;  // bins 64..127

  void set(int bin) {
    if (bin < 64) {
      lo |= uint64_t{1} << bin;
    } else {
      hi |= uint64_t{1} << (bin - 64);
    }
  }
  [[nodiscard]] bool test(int bin) const {
    return bin < 64 ? ((lo >> bin) & 1U) != 0 : ((hi >> (bin - 64)) & 1U) != 0;
  }
  [[nodiscard]] bool any() const { return (lo | hi) != 0; }
  [[nodiscard]] int count() const { return std::popcount(lo) + std::popcount(hi); }
  BinMask& operator|=(const BinMask& o) {
    lo |= o.lo;
    hi |= o.hi;
    return *this;
  }
  friend BinMask operator&(const BinMask& a, const BinMask& b) { return {a.lo & b.lo, a.hi & b.hi}; }
  friend bool operator==(const BinMask&, const BinMask&) = default;
};

// Distances, in bins, from the fractional bin position `k0 + frac` (0 <= frac < 1) to the
// nearest set bin at or below k0 and the nearest set bin above k0, going round the circle of
// `bins` bins. `mask` must be non-empty and have no bit at or above `bins`. With one set bin
// both are the same bin, reached from either side.
struct NearestBins {
  int below = 0;  // set bin k0 - below (mod bins), below >= 0
  int above = 0;  // set bin k0 + above (mod bins), above >= 1
};
[[nodiscard]] NearestBins nearest_set_bins(const BinMask& mask, int bins, int k0);

// The largest cosine between the bearing at fractional bin position `position_bins`
// (0 <= position < bins) and any bin of the non-empty `mask`: paper Eq. (4) inner term,
// max_b cos(angle(b) - bearing). Allocation-free, constant time.
[[nodiscard]] float best_cosine_in_mask(const BinMask& mask, int bins, double position_bins);

// The fast path for masks of one word (bins <= 64), used by the localizer's inner loop and by
// VisibilityMap::best_cosine. Angles are fractions of a turn in 32-bit fixed point (2^32 = one
// turn), so adding two of them wraps around by itself.
[[nodiscard]] inline uint32_t turn_of(double rad) {
  constexpr double kTurn = 2 * std::numbers::pi;
  constexpr double kUnitsPerRad = 4294967296.0 / kTurn;
  if (!(std::abs(rad) < 1e9)) rad = std::isfinite(rad) ? std::fmod(rad, kTurn) : 0.0;
  return static_cast<uint32_t>(static_cast<int64_t>(rad * kUnitsPerRad));
}

// Distance from the bearing `turn` to the nearest bin of `mask`, in 32.32 fixed-point bins
// (at most bins / 2). `mask` must be non-zero with no bit at or above `bins` (1..64).
// Branch-free: rotating the bin at or below the bearing to the top, the leading zeros count
// down to the nearest set bin; rotating the bin above it to the bottom, the trailing zeros
// count up. Going round through bits bins..63, which are clear, lands on a real bin.
[[nodiscard]] inline uint64_t nearest_bin_distance(uint64_t mask, int bins, uint32_t turn) {
  const uint64_t t = uint64_t{turn} * static_cast<uint64_t>(bins);  // the bearing in 32.32 bins
  const int k0 = static_cast<int>(t >> 32);                         // bin at or just below it
  const auto frac = static_cast<int64_t>(t & 0xFFFFFFFFU);
  const int below = (k0 - std::countl_zero(std::rotl(mask, 63 - k0))) & 63;
  const int above = (k0 + 1 + std::countr_zero(std::rotr(mask, k0 + 1))) & 63;
  int down = k0 - below;  // whole bins from `below` up to k0, going round when it is above k0
  down += (down >> 31) & bins;
  int up = above - k0;  // whole bins from k0 up to `above`, going round when it is not above k0
  up += ((up - 1) >> 31) & bins;
  const int64_t d_down = (int64_t{down} << 32) + frac;
  const int64_t d_up = (int64_t{up} << 32) - frac;
  return static_cast<uint64_t>(d_down < d_up ? d_down : d_up);
}

// cos(x) for 0 <= x <= pi to far below float precision, as -sin(x - pi/2) by its Taylor
// series to degree 13 (error < 1e-9 on [-pi/2, pi/2]); about 8 multiplications.
[[nodiscard]] inline double cos_0_pi(double x) {
  const double y = x - std::numbers::pi / 2;
  const double y2 = y * y;
  const double s =
      y * (1 + y2 * (-1.0 / 6 +
                     y2 * (1.0 / 120 + y2 * (-1.0 / 5040 + y2 * (1.0 / 362880 + y2 * (-1.0 / 39916800 +
                                                                                      y2 / 6227020800.0))))));
  return -s;
}

// best_cosine_in_mask for a one-word mask and a bearing given by turn_of().
[[nodiscard]] inline float best_cosine_in_word(uint64_t mask, int bins, uint32_t turn) {
  const double radians_per_unit = 2 * std::numbers::pi / 4294967296.0 / bins;
  return static_cast<float>(
      cos_0_pi(static_cast<double>(nearest_bin_distance(mask, bins, turn)) * radians_per_unit));
}

// cos of a distance given by nearest_bin_distance(), from a table of about 8,192 entries over
// a turn, linearly interpolated (error below 1e-7): the localizer's inner loop, where this is
// faster than cos_0_pi.
class BinCosineTable {
 public:
  BinCosineTable() = default;
  explicit BinCosineTable(int bins);  // 1..64

  [[nodiscard]] float operator()(uint64_t distance) const {
    const uint64_t steps = distance * steps_per_bin_;  // 32.32 table steps
    const auto k = static_cast<size_t>(steps >> 32);
    const float f = static_cast<float>(steps & 0xFFFFFFFFU) * 0x1p-32F;
    return table_[k] + f * (table_[k + 1] - table_[k]);
  }

 private:
  uint64_t steps_per_bin_ = 0;
  std::vector<float> table_;  // cos(2 pi m / (bins * steps_per_bin)), m = 0..half a turn + 1
};

}  // namespace floorcue
