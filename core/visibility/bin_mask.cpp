#include "core/visibility/bin_mask.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace floorcue {

namespace {

// Bits 0..k of a word (0 <= k <= 63) and bits above k.
uint64_t bits_up_to(int k) { return ~uint64_t{0} >> (63 - k); }
uint64_t bits_above(int k) { return k >= 63 ? 0 : ~uint64_t{0} << (k + 1); }
int highest_bit(uint64_t w) { return 63 - std::countl_zero(w); }

// Highest set bin <= k, or -1.
int highest_at_or_below(const BinMask& m, int k) {
  if (k >= 64) {
    const uint64_t h = m.hi & bits_up_to(k - 64);
    if (h != 0) return 64 + highest_bit(h);
    return m.lo != 0 ? highest_bit(m.lo) : -1;
  }
  const uint64_t l = m.lo & bits_up_to(k);
  return l != 0 ? highest_bit(l) : -1;
}

// Lowest set bin > k, or -1.
int lowest_above(const BinMask& m, int k) {
  if (k < 64) {
    const uint64_t l = m.lo & bits_above(k);
    if (l != 0) return std::countr_zero(l);
    return m.hi != 0 ? 64 + std::countr_zero(m.hi) : -1;
  }
  const uint64_t h = m.hi & bits_above(k - 64);
  return h != 0 ? 64 + std::countr_zero(h) : -1;
}

int highest_set(const BinMask& m) { return m.hi != 0 ? 64 + highest_bit(m.hi) : highest_bit(m.lo); }
int lowest_set(const BinMask& m) { return m.lo != 0 ? std::countr_zero(m.lo) : 64 + std::countr_zero(m.hi); }

}  // namespace

NearestBins nearest_set_bins(const BinMask& mask, int bins, int k0) {
  NearestBins out;
  const int below = highest_at_or_below(mask, k0);
  out.below = below >= 0 ? k0 - below : k0 + bins - highest_set(mask);
  const int above = lowest_above(mask, k0);
  out.above = above >= 0 ? above - k0 : lowest_set(mask) + bins - k0;
  return out;
}

float best_cosine_in_mask(const BinMask& mask, int bins, double position_bins) {
  const int k0 = std::clamp(static_cast<int>(position_bins), 0, bins - 1);
  const double frac = position_bins - k0;
  const NearestBins n = nearest_set_bins(mask, bins, k0);
  // cos decreases on [0, pi]: the nearest visible bin gives the best cosine.
  const double distance_bins = std::min(frac + n.below, n.above - frac);
  return static_cast<float>(cos_0_pi(distance_bins * (2 * std::numbers::pi / bins)));
}

BinCosineTable::BinCosineTable(int bins) {
  constexpr int kStepsPerTurn = 8192;
  steps_per_bin_ = static_cast<uint64_t>((kStepsPerTurn + bins - 1) / bins);
  const uint64_t steps_per_turn = steps_per_bin_ * static_cast<uint64_t>(bins);
  // Half a turn, plus one entry so that interpolating at exactly half a turn stays inside.
  const size_t half_turn = steps_per_turn / 2;
  table_.reserve(half_turn + 2);
  for (size_t m = 0; m <= half_turn + 1; ++m) {
    table_.push_back(static_cast<float>(
        std::cos(2 * std::numbers::pi * static_cast<double>(m) / static_cast<double>(steps_per_turn))));
  }
}

}  // namespace floorcue
