#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/visibility/bin_mask.hpp"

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

  // The same for the hot loop, for a world bearing given by turn_of(): the branch-free search
  // of core/visibility/bin_mask.hpp, and the cosine from a table.
  [[nodiscard]] float best_cosine_at(uint64_t mask, uint32_t turn) const {
    return mask == 0 ? kNotVisible : cosine_(nearest_bin_distance(mask, bins_, turn));
  }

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
  std::vector<uint64_t> masks_;
  BinCosineTable cosine_;
};

}  // namespace floorcue
