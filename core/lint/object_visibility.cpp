#include "core/lint/object_visibility.hpp"

#include <cmath>
#include <numbers>
#include <vector>

namespace floorcue {

namespace {

// Marches from the centre of (col, row) along (dx, dy) while cells are free; true when it
// meets a cell where the robot fits.
bool ray_reaches_fit(const cv::Mat& free, const cv::Mat& fits, int col, int row, double dx, double dy,
                     double max_range_px) {
  const double step = 0.5;
  const double limit = max_range_px > 0 ? max_range_px : static_cast<double>(free.cols + free.rows);
  double x = col + 0.5;
  double y = row + 0.5;
  for (double t = step; t <= limit; t += step) {
    const int c = static_cast<int>(std::floor(x + dx * t));
    const int r = static_cast<int>(std::floor(y + dy * t));
    if (c < 0 || r < 0 || c >= free.cols || r >= free.rows) return false;
    if (free.at<uint8_t>(r, c) == 0) return false;
    if (fits.at<uint8_t>(r, c) != 0) return true;
  }
  return false;
}

}  // namespace

bool visible_from_robot_cells(const cv::Mat& free, const cv::Mat& fits, const CellBox& box,
                              const RayCheckConfig& config) {
  if (box.empty()) return false;
  std::vector<cv::Point> starts;
  for (int r = std::max(0, box.r0 - 1); r <= std::min(free.rows - 1, box.r1 + 1); ++r) {
    for (int c = std::max(0, box.c0 - 1); c <= std::min(free.cols - 1, box.c1 + 1); ++c) {
      if (free.at<uint8_t>(r, c) == 0) continue;
      if (fits.at<uint8_t>(r, c) != 0) return true;
      starts.emplace_back(c, r);
    }
  }
  const size_t stride = starts.size() > static_cast<size_t>(config.max_start_cells)
                            ? (starts.size() + config.max_start_cells - 1) / config.max_start_cells
                            : 1;
  for (int k = 0; k < config.directions; ++k) {
    const double a = 2.0 * std::numbers::pi * k / config.directions;
    const double dx = std::cos(a);
    const double dy = std::sin(a);
    for (size_t i = 0; i < starts.size(); i += stride) {
      if (ray_reaches_fit(free, fits, starts[i].x, starts[i].y, dx, dy, config.max_range_px)) return true;
    }
  }
  return false;
}

}  // namespace floorcue
