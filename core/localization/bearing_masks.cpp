#include "core/localization/bearing_masks.hpp"

#include <numbers>
#include <string>

#include "core/common/error.hpp"

namespace floorcue {

BearingMasks::BearingMasks(int width_px, int height_px, int bins, int classes)
    : width_(width_px), height_(height_px), bins_(bins), classes_(classes) {
  if (bins < 1 || bins > kMaxBins)
    throw Error("visibility bins must be in [1, 64], not " + std::to_string(bins));
  if (width_px < 0 || height_px < 0 || classes < 0) throw Error("negative visibility map size");
  cosine_ = BinCosineTable(bins);
  masks_.assign(static_cast<size_t>(width_px) * static_cast<size_t>(height_px) * static_cast<size_t>(classes),
                0);
}

double BearingMasks::bin_angle_rad(int k) const { return 2.0 * std::numbers::pi * k / bins_; }

float BearingMasks::best_cosine(int col, int row, int class_index, double bearing_rad) const {
  if (col < 0 || row < 0 || col >= width_ || row >= height_ || class_index < 0 || class_index >= classes_) {
    return kNotVisible;
  }
  return best_cosine_at(mask(col, row, class_index), turn_of(bearing_rad));
}

}  // namespace floorcue
