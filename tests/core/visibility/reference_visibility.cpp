#include "tests/core/visibility/reference_visibility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace floorcue::test {

namespace {

// Class bits per cell: bit c = an object of class index c (not dynamic) overlaps the cell's
// interior, by testing each cell square against the rectangle in metres.
std::vector<uint64_t> class_raster(const SemanticMap& map, const Level& level) {
  const OccupancyGrid& g = level.floor_plan.grid;
  std::vector<uint64_t> bits(static_cast<size_t>(g.width_px()) * static_cast<size_t>(g.height_px()), 0);
  const double res = g.resolution_m_per_px();
  const double tol = 1e-6 * res;
  for (const Object& o : level.objects) {
    const int c = map.class_index(o.class_name);
    if (c < 0 || map.classes[static_cast<size_t>(c)].dynamic) continue;
    const Rect r = o.rect.normalized();
    const bool thin_x = r.width_m() < tol;
    const bool thin_y = r.height_m() < tol;
    for (int row = 0; row < g.height_px(); ++row) {
      const Point2 lo = g.corner(0, row + 1);  // bottom-left corner of this row's cells
      const double y0 = lo.y();
      const double y1 = y0 + res;
      // A line on a cell edge belongs to the cell below it in the image (larger row).
      const bool in_y = thin_y ? (r.y_min_m > y0 + tol && r.y_min_m <= y1 + tol) : (r.y_min_m < y1 - tol && r.y_max_m > y0 + tol);
      if (!in_y) continue;
      for (int col = 0; col < g.width_px(); ++col) {
        const double x0 = g.corner(col, 0).x();
        const double x1 = x0 + res;
        const bool in_x = thin_x ? (r.x_min_m >= x0 - tol && r.x_min_m < x1 - tol) : (r.x_min_m < x1 - tol && r.x_max_m > x0 + tol);
        if (in_x) bits[g.index(col, row)] |= uint64_t{1} << c;
      }
    }
  }
  return bits;
}

// Class bits seen by one ray.
uint64_t trace(const OccupancyGrid& g, const std::vector<uint64_t>& bits, int col, int row, double angle,
               double range_cells) {
  const double dx = std::cos(angle);
  const double dy = -std::sin(angle);  // image rows grow downwards
  const double inf = std::numeric_limits<double>::infinity();
  const bool move_x = std::abs(dx) > 1e-12;
  const bool move_y = std::abs(dy) > 1e-12;
  const int sx = dx > 0 ? 1 : -1;
  const int sy = dy > 0 ? 1 : -1;
  const double delta_x = move_x ? 1.0 / std::abs(dx) : inf;
  const double delta_y = move_y ? 1.0 / std::abs(dy) : inf;
  double t_x = 0.5 * delta_x;
  double t_y = 0.5 * delta_y;
  uint64_t seen = bits[g.index(col, row)];
  bool stop = false;
  auto visit = [&](int c, int r) {
    if (!g.contains(c, r)) {
      stop = true;
      return;
    }
    seen |= bits[g.index(c, r)];
    if (!g.is_free(c, r)) stop = true;
  };
  while (!stop) {
    const double t = std::min(t_x, t_y);
    if (range_cells > 0 && t > range_cells) break;
    if (std::abs(t_x - t_y) <= 1e-9 * std::max(1.0, t)) {
      visit(col + sx, row);
      visit(col, row + sy);
      if (stop) break;
      col += sx;
      row += sy;
      t_x += delta_x;
      t_y += delta_y;
    } else if (t_x < t_y) {
      col += sx;
      t_x += delta_x;
    } else {
      row += sy;
      t_y += delta_y;
    }
    visit(col, row);
  }
  return seen;
}

}  // namespace

ReferenceVisibility reference_visibility(const SemanticMap& map, size_t level_index, int bins, double max_range_m) {
  const Level& level = map.levels[level_index];
  const OccupancyGrid& g = level.floor_plan.grid;
  ReferenceVisibility ref;
  ref.width = g.width_px();
  ref.height = g.height_px();
  ref.bins = bins;
  ref.classes = static_cast<int>(map.classes.size());
  ref.masks.assign(static_cast<size_t>(ref.width) * static_cast<size_t>(ref.height) * map.classes.size(), {});
  const std::vector<uint64_t> bits = class_raster(map, level);
  const double range_cells = max_range_m / g.resolution_m_per_px();
  for (int row = 0; row < ref.height; ++row) {
    for (int col = 0; col < ref.width; ++col) {
      if (!g.is_free(col, row)) continue;
      for (int k = 0; k < bins; ++k) {
        const uint64_t seen = trace(g, bits, col, row, 2 * std::numbers::pi * k / bins, range_cells);
        for (int c = 0; c < ref.classes; ++c) {
          if (((seen >> c) & 1U) != 0) {
            ref.masks[(g.index(col, row)) * static_cast<size_t>(ref.classes) + static_cast<size_t>(c)].set(k);
          }
        }
      }
    }
  }
  return ref;
}

}  // namespace floorcue::test
