#pragma once

#include <bit>
#include <cstdint>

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

}  // namespace floorcue
