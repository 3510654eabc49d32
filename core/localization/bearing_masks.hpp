#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>
#include <vector>

namespace floorcue {

// The localizer's copy of the semantic visibility map (paper Sec. III-D), laid out for the
// semantic model's inner loop: for every cell and every semantic class, a bitmask of the
// bearing bins in which an object of the class is visible. Bin k points at world angle
// 2 pi k / bins (the convention of core/visibility). Cells use the occupancy grid's (col, row),
// row 0 = top image row. At most 64 bins.
//
// The masks of one cell are adjacent in memory, so the detections of one particle read one
// or two cache lines.
class BearingMasks {
 public:
  static constexpr float kNotVisible = -2.0F;  // best_cosine() when no bin sees the class
  static constexpr int kMaxBins = 64;

  BearingMasks() = default;
  // All masks empty. Throws floorcue::Error when bins is not in [1, 64].
  BearingMasks(int width_px, int height_px, int bins, int classes);

  [[nodiscard]] int width_px() const { return width_; }
  [[nodiscard]] int height_px() const { return height_; }
  [[nodiscard]] int bins() const { return bins_; }
  [[nodiscard]] int classes() const { return classes_; }
  [[nodiscard]] bool empty() const { return masks_.empty(); }

  void set(int col, int row, int class_index, uint64_t mask) { masks_[index(col, row, class_index)] = mask; }
  [[nodiscard]] uint64_t mask(int col, int row, int class_index) const {
    return masks_[index(col, row, class_index)];
  }
  // All class masks of the cell at flat index row * width + col.
  [[nodiscard]] const uint64_t* cell(size_t flat_cell) const {
    return masks_.data() + flat_cell * static_cast<size_t>(classes_);
  }

  // Bearing (world frame, radians) of bin k.
  [[nodiscard]] double bin_angle_rad(int k) const;

  // max over the visible bins b of cos(angle(b) - bearing): O(1), no allocation. Only the two
  // visible bins nearest to the bearing on either side can be the best, and they are found
  // with two bit scans.
  [[nodiscard]] float best_cosine(int col, int row, int class_index, double bearing_rad) const;

  // The same for the hot loop: `t` is the bearing in bins, already in [0, bins). The cosine of
  // the angular distance to the nearest visible bin comes from a table (kCosSteps entries over
  // half a turn, linearly interpolated: error below 1e-7), so no trigonometry is needed.
  [[nodiscard]] float best_cosine_at(uint64_t mask, double t) const {
    if (mask == 0) return kNotVisible;
    const int below = std::min(static_cast<int>(t), bins_ - 1);  // bin at or just below the bearing
    const int above = below + 1 == bins_ ? 0 : below + 1;
    // Nearest visible bin at or below `below`, wrapping around to the highest one.
    const uint64_t low = below >= 63 ? mask : mask & ((uint64_t{2} << below) - 1);
    const int i = 63 - std::countl_zero(low != 0 ? low : mask);
    // Nearest visible bin at or above `above`, wrapping around to the lowest one.
    const uint64_t high = mask >> above;
    const int j = high != 0 ? above + std::countr_zero(high) : std::countr_zero(mask);
    double di = t - i;  // bins from i up to the bearing, going round when i is above it
    if (di < 0.0) di += bins_;
    double dj = j - t;  // bins from the bearing up to j
    if (dj < 0.0) dj += bins_;
    const double d = (di < dj ? di : dj) * steps_per_bin_;  // [0, bins / 2] bins -> [0, kCosSteps]
    const auto k = static_cast<size_t>(d);
    const double f = d - static_cast<double>(k);
    return static_cast<float>(cos_table_[k] + f * (cos_table_[k + 1] - cos_table_[k]));
  }
  static constexpr int kCosSteps = 4096;

  [[nodiscard]] double bins_per_rad() const { return bins_per_rad_; }

 private:
  [[nodiscard]] size_t index(int col, int row, int class_index) const {
    return (static_cast<size_t>(row) * static_cast<size_t>(width_) + static_cast<size_t>(col)) *
               static_cast<size_t>(classes_) +
           static_cast<size_t>(class_index);
  }

  int width_ = 0;
  int height_ = 0;
  int bins_ = 0;
  int classes_ = 0;
  double bins_per_rad_ = 0.0;
  std::vector<uint64_t> masks_;
  double steps_per_bin_ = 0.0;     // kCosSteps / (bins / 2)
  std::vector<double> cos_table_;  // cos(pi m / kCosSteps), m = 0..kCosSteps + 1
};

}  // namespace floorcue
