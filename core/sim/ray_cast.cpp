#include "core/sim/ray_cast.hpp"

#include <cmath>

namespace floorcue::sim {

double cast_ray(const OccupancyGrid& grid, const Point2& from, double angle_rad, double max_range_m) {
  const double res = grid.resolution_m_per_px();
  // Cell coordinates with j growing upwards (row = height - 1 - j).
  const double gx = (from.x() - grid.origin_m().x()) / res;
  const double gy = (from.y() - grid.origin_m().y()) / res;
  int col = static_cast<int>(std::floor(gx));
  int j = static_cast<int>(std::floor(gy));
  const double dx = std::cos(angle_rad);
  const double dy = std::sin(angle_rad);
  const int step_col = dx > 0 ? 1 : -1;
  const int step_j = dy > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  // Ray parameter (in cells) at the next vertical / horizontal cell boundary, and per cell.
  const double delta_x = dx != 0.0 ? std::abs(1.0 / dx) : inf;
  const double delta_y = dy != 0.0 ? std::abs(1.0 / dy) : inf;
  double next_x = dx > 0 ? (col + 1 - gx) * delta_x : dx < 0 ? (gx - col) * delta_x : inf;
  double next_y = dy > 0 ? (j + 1 - gy) * delta_y : dy < 0 ? (gy - j) * delta_y : inf;
  const double max_cells = max_range_m / res;
  double t = 0.0;
  for (;;) {
    const int row = grid.height_px() - 1 - j;
    if (!grid.contains(col, row)) return kNoReturn;
    if (grid.state(col, row) == CellState::kOccupied) return t * res;
    if (next_x < next_y) {
      t = next_x;
      next_x += delta_x;
      col += step_col;
    } else {
      t = next_y;
      next_y += delta_y;
      j += step_j;
    }
    if (t > max_cells) return kNoReturn;
  }
}

double ray_disc_distance(const Point2& from, const Point2& dir, const Point2& centre, double radius_m) {
  const Point2 f = from - centre;
  const double b = f.dot(dir);
  const double c = f.squaredNorm() - radius_m * radius_m;
  const double disc = b * b - c;
  if (disc < 0.0) return std::numeric_limits<double>::infinity();
  const double s = std::sqrt(disc);
  const double t0 = -b - s;
  if (t0 >= 0.0) return t0;
  return -b + s >= 0.0 ? 0.0 : std::numeric_limits<double>::infinity();  // inside: 0; behind: none
}

}  // namespace floorcue::sim
