#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/map/geometry.hpp"

namespace floorcue {

// What a cell is for localization.
enum class CellState : uint8_t { kFree = 0, kOccupied = 1, kUnknown = 2 };

// A floor plan as an occupancy grid with nav2 map_server semantics.
//
// Values are nav_msgs/OccupancyGrid's: -1 unknown, 0 (free) ... 100 (occupied).
// Storage is row-major with row 0 the TOP image row (as in the image file).
// Frames (map_server convention): the origin is the lower-left corner of the bottom-left
// pixel; world (x, y) lies in column floor((x - ox) / res) and row H-1-floor((y - oy) / res);
// the centre of pixel (u, v) is (ox + (u + 1/2) res, oy + (H - v - 1/2) res).
class OccupancyGrid {
 public:
  OccupancyGrid() = default;
  OccupancyGrid(int width_px, int height_px, double resolution_m_per_px, Point2 origin_m, int8_t fill = -1);

  [[nodiscard]] int width_px() const { return width_; }
  [[nodiscard]] int height_px() const { return height_; }
  [[nodiscard]] double resolution_m_per_px() const { return resolution_; }
  [[nodiscard]] const Point2& origin_m() const { return origin_; }
  [[nodiscard]] double width_m() const { return width_ * resolution_; }
  [[nodiscard]] double height_m() const { return height_ * resolution_; }
  [[nodiscard]] bool empty() const { return width_ == 0 || height_ == 0; }

  [[nodiscard]] bool contains(int col, int row) const {
    return col >= 0 && row >= 0 && col < width_ && row < height_;
  }
  [[nodiscard]] int8_t value(int col, int row) const { return values_[index(col, row)]; }
  void set_value(int col, int row, int8_t v) { values_[index(col, row)] = v; }
  // Free: 0 <= value < 50; occupied: value >= 50; unknown: -1 (trinary maps hold 0/100/-1).
  [[nodiscard]] CellState state(int col, int row) const { return classify(value(col, row)); }
  [[nodiscard]] bool is_free(int col, int row) const {
    return contains(col, row) && state(col, row) == CellState::kFree;
  }
  [[nodiscard]] static CellState classify(int8_t v) {
    if (v < 0) return CellState::kUnknown;
    return v >= 50 ? CellState::kOccupied : CellState::kFree;
  }

  // Cell (column, row) holding world point p; may lie outside the grid.
  [[nodiscard]] Eigen::Vector2i world_to_cell(const Point2& p) const;
  [[nodiscard]] Point2 cell_center(int col, int row) const;
  // World coordinates of a pixel-corner lattice point (col, row may be fractional): the
  // top-left corner of pixel (u, v) is corner(u, v); corner(W, H) is the bottom-right one.
  [[nodiscard]] Point2 corner(double col, double row) const;
  // Inverse of corner().
  [[nodiscard]] Eigen::Vector2d world_to_pixel(const Point2& p) const;
  // World rectangle covered by the whole grid.
  [[nodiscard]] Rect bounds() const;

  [[nodiscard]] const std::vector<int8_t>& values() const { return values_; }
  [[nodiscard]] size_t index(int col, int row) const {
    return static_cast<size_t>(row) * static_cast<size_t>(width_) + static_cast<size_t>(col);
  }

 private:
  int width_ = 0;
  int height_ = 0;
  double resolution_ = 0.05;
  Point2 origin_ = Point2::Zero();
  std::vector<int8_t> values_;
};

}  // namespace floorcue
