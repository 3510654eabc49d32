#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "core/map/geometry.hpp"
#include "core/map/occupancy_grid.hpp"

namespace floorcue {

// Cell rasterization of drawing geometry (in map metres) onto a CV_8U mask the size of a grid
// (row 0 = top image row, as OccupancyGrid). The rules, which the tests check cell by cell:
//   - a line (any width) marks every cell its centre line passes through: the cells whose
//     half-open square [x0, x1) x [y0, y1) the segment crosses, where an end point lying exactly on
//     a cell edge does not reach into the next cell. Lines are 8-connected, so a 4-connected flood
//     fill never leaks through them;
//   - a line of width w > 0 also marks the cells whose centre lies within the band of width w
//     around each segment (flat ends) or within w/2 of an inner vertex (round joins);
//   - a filled area marks the cells whose centre lies inside it (even-odd over all rings, so rings
//     inside rings are holes) and, as lines, the cells its edges pass through, except for edges
//     lying exactly on a cell line (so an area on cell lines marks exactly the cells it covers).

// The grid geometry for an extent in metres: `margin_m` added on every side, the origin snapped
// down to a multiple of the resolution so that cell edges fall on multiples of it in map metres.
// floorcue::Error when the extent is invalid or the grid would exceed `max_cells`.
[[nodiscard]] OccupancyGrid make_cad_frame(const Rect& extent_m, double resolution_m_per_px, double margin_m,
                                           int64_t max_cells);

class CellPainter {
 public:
  // Paints `value` into `mask` (CV_8U, frame-sized), using only the geometry of `frame`.
  CellPainter(const OccupancyGrid& frame, cv::Mat& mask, uint8_t value = 255);

  void line(const std::vector<Point2>& path_m, double width_m = 0.0);
  void area(const std::vector<std::vector<Point2>>& rings_m);
  // Cells whose centre lies inside the rectangle (no outline: a rectangle on cell edges marks
  // exactly the cells it covers).
  void rect(const Rect& rect_m);

 private:
  [[nodiscard]] Eigen::Vector2d to_px(const Point2& p) const;  // x right, y UP, in cells
  void mark(int col, int up_row);
  void traverse(const Eigen::Vector2d& a, const Eigen::Vector2d& b);
  void fill_rings(const std::vector<std::vector<Eigen::Vector2d>>& rings);
  void disc(const Eigen::Vector2d& c, double radius_px);

  const OccupancyGrid& frame_;
  cv::Mat& mask_;
  uint8_t value_;
};

}  // namespace floorcue
