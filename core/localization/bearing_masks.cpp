#include "core/localization/bearing_masks.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/common/error.hpp"

namespace floorcue {

BearingMasks::BearingMasks(int width_px, int height_px, int bins, int classes)
    : width_(width_px), height_(height_px), bins_(bins), classes_(classes) {
  if (bins < 1 || bins > kMaxBins)
    throw Error("visibility bins must be in [1, 64], not " + std::to_string(bins));
  if (width_px < 0 || height_px < 0 || classes < 0) throw Error("negative visibility map size");
  bins_per_rad_ = bins / (2.0 * std::numbers::pi);
  masks_.assign(static_cast<size_t>(width_px) * static_cast<size_t>(height_px) * static_cast<size_t>(classes),
                0);
  // Half a turn, plus one entry so that interpolating at exactly half a turn stays inside.
  steps_per_bin_ = 2.0 * kCosSteps / bins;
  cos_table_.reserve(kCosSteps + 2);
  for (int m = 0; m <= kCosSteps + 1; ++m) cos_table_.push_back(std::cos(std::numbers::pi * m / kCosSteps));
}

double BearingMasks::bin_angle_rad(int k) const { return 2.0 * std::numbers::pi * k / bins_; }

float BearingMasks::best_cosine(int col, int row, int class_index, double bearing_rad) const {
  if (col < 0 || row < 0 || col >= width_ || row >= height_ || class_index < 0 || class_index >= classes_) {
    return kNotVisible;
  }
  double t = bearing_rad * bins_per_rad_;
  t -= bins_ * std::floor(t / bins_);
  if (!(t >= 0.0 && t < bins_)) t = 0.0;  // not finite, or rounding up to exactly bins
  return best_cosine_at(mask(col, row, class_index), t);
}

}  // namespace floorcue
