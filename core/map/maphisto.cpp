#include "core/map/maphisto.hpp"

#include <algorithm>
#include <cmath>

namespace floorcue {

bool is_maphisto_path(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    return std::filesystem::is_regular_file(path / kMaphistoConfigName, ec);
  }
  return path.filename() == kMaphistoConfigName;
}

Rect maphisto_pixels_to_world(const PixelRect& px, const OccupancyGrid& grid) {
  const int x1 = std::min(px[0], px[2]);
  const int x2 = std::max(px[0], px[2]);
  const int y1 = std::min(px[1], px[3]);
  const int y2 = std::max(px[1], px[3]);
  // Inclusive pixels: the far edges are the corners after the last column / row.
  const Point2 bottom_left = grid.corner(x1, y2 + 1);
  const Point2 top_right = grid.corner(x2 + 1, y1);
  return {bottom_left.x(), bottom_left.y(), top_right.x(), top_right.y()};
}

PixelRect world_to_maphisto_pixels(const Rect& rect, const OccupancyGrid& grid) {
  const Rect r = rect.normalized();
  const Eigen::Vector2d top_left = grid.world_to_pixel({r.x_min_m, r.y_max_m});
  const Eigen::Vector2d bottom_right = grid.world_to_pixel({r.x_max_m, r.y_min_m});
  const int x1 = static_cast<int>(std::lround(top_left.x()));
  const int y1 = static_cast<int>(std::lround(top_left.y()));
  // Corner lattice -> inclusive last pixel; never less than one pixel.
  const int x2 = std::max(x1, static_cast<int>(std::lround(bottom_right.x())) - 1);
  const int y2 = std::max(y1, static_cast<int>(std::lround(bottom_right.y())) - 1);
  return {x1, y1, x2, y2};
}

}  // namespace floorcue
