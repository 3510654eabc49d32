#include "core/signs/sign_reading.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/pose2.hpp"

namespace floorcue {

Point2 sign_front(const Sign& sign, double resolution_m) {
  return sign.position + 0.5 * resolution_m * Point2(std::cos(sign.facing_rad), std::sin(sign.facing_rad));
}

namespace {

// No occupied cell on the segment a -> b: the cells a walk of quarter-cell steps visits.
bool line_of_sight(const OccupancyGrid& grid, const Point2& a, const Point2& b) {
  const double step = 0.25 * grid.resolution_m_per_px();
  const double length = (b - a).norm();
  const int steps = static_cast<int>(std::ceil(length / step));
  Eigen::Vector2i last(-1, -1);
  for (int i = 0; i <= steps; ++i) {
    const Point2 p = steps == 0 ? a : Point2(a + (b - a) * (static_cast<double>(i) / steps));
    const Eigen::Vector2i c = grid.world_to_cell(p);
    if (c == last) continue;
    last = c;
    if (!grid.contains(c.x(), c.y())) return false;
    if (grid.state(c.x(), c.y()) == CellState::kOccupied) return false;
  }
  return true;
}

}  // namespace

bool can_read(const OccupancyGrid& sight, const Sign& sign, const Point2& from, const SignReadingConfig& config) {
  const Point2 front = sign_front(sign, sight.resolution_m_per_px());
  const Point2 to_reader = from - sign.position;
  const double distance = to_reader.norm();
  if (distance > config.max_range_m || distance < config.min_range_m || distance <= 0.0) return false;
  const double off_normal = std::abs(wrap_angle(std::atan2(to_reader.y(), to_reader.x()) - sign.facing_rad));
  if (off_normal > config.max_angle_rad) return false;
  return line_of_sight(sight, from, front);
}

std::vector<size_t> readable_cells(const OccupancyGrid& grid, const Sign& sign, const SignReadingConfig& config) {
  std::vector<size_t> cells;
  if (grid.empty()) return cells;
  const double r = config.max_range_m;
  // Rows grow downwards in the image, so the corners' rows come in either order.
  const Eigen::Vector2i a = grid.world_to_cell(sign.position - Point2(r, r));
  const Eigen::Vector2i b = grid.world_to_cell(sign.position + Point2(r, r));
  const int row_end = std::min(std::max(a.y(), b.y()), grid.height_px() - 1);
  const int col_end = std::min(std::max(a.x(), b.x()), grid.width_px() - 1);
  for (int row = std::max(std::min(a.y(), b.y()), 0); row <= row_end; ++row) {
    for (int col = std::max(std::min(a.x(), b.x()), 0); col <= col_end; ++col) {
      if (!grid.is_free(col, row)) continue;
      if (can_read(grid, sign, grid.cell_center(col, row), config)) cells.push_back(grid.index(col, row));
    }
  }
  std::sort(cells.begin(), cells.end());
  return cells;
}

}  // namespace floorcue
