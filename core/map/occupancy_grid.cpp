#include "core/map/occupancy_grid.hpp"

#include <cmath>

namespace floorcue {

OccupancyGrid::OccupancyGrid(int width_px, int height_px, double resolution_m_per_px, Point2 origin_m,
                             int8_t fill)
    : width_(width_px),
      height_(height_px),
      resolution_(resolution_m_per_px),
      origin_(std::move(origin_m)),
      values_(static_cast<size_t>(width_px) * static_cast<size_t>(height_px), fill) {}

Eigen::Vector2i OccupancyGrid::world_to_cell(const Point2& p) const {
  const int col = static_cast<int>(std::floor((p.x() - origin_.x()) / resolution_));
  const int row = height_ - 1 - static_cast<int>(std::floor((p.y() - origin_.y()) / resolution_));
  return {col, row};
}

Point2 OccupancyGrid::cell_center(int col, int row) const {
  return {origin_.x() + (col + 0.5) * resolution_, origin_.y() + (height_ - row - 0.5) * resolution_};
}

Point2 OccupancyGrid::corner(double col, double row) const {
  return {origin_.x() + col * resolution_, origin_.y() + (height_ - row) * resolution_};
}

Eigen::Vector2d OccupancyGrid::world_to_pixel(const Point2& p) const {
  return {(p.x() - origin_.x()) / resolution_, height_ - (p.y() - origin_.y()) / resolution_};
}

Rect OccupancyGrid::bounds() const {
  return {origin_.x(), origin_.y(), origin_.x() + width_m(), origin_.y() + height_m()};
}

}  // namespace floorcue
