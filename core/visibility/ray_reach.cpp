#include "core/visibility/ray_reach.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace floorcue {

namespace {

constexpr double kMargin_cells = 1.0;  // the candidate strip is this much wider than needed

// Chebyshev distance from a cell to the nearest cell of the box (0 inside).
int gap_to(const GridBox& b, int col, int row) {
  const int gc = std::max({b.col_min - col, 0, col - b.col_max});
  const int gr = std::max({b.row_min - row, 0, row - b.row_max});
  return std::max(gc, gr);
}

// True once the ray, moving by (step_col, step_row), can no longer get to the box.
bool moved_past(const GridBox& b, const RayDirection& d, int col, int row) {
  if ((d.step_col > 0 && col > b.col_max) || (d.step_col < 0 && col < b.col_min)) return true;
  if (d.step_col == 0 && (col < b.col_min || col > b.col_max)) return true;
  if ((d.step_row > 0 && row > b.row_max) || (d.step_row < 0 && row < b.row_min)) return true;
  return d.step_row == 0 && (row < b.row_min || row > b.row_max);
}

// Interval [lo, hi] of the path parameters t >= 0 (at most t_max) at which a ray whose
// coordinate starts at `start` and changes by `rate` per unit t lies within [a, b].
bool parameter_interval(double start, double rate, double a, double b, double t_max, double& lo, double& hi) {
  if (rate == 0.0) {
    lo = 0.0;
    hi = t_max;
    return start >= a && start <= b;
  }
  const double t1 = (a - start) / rate;
  const double t2 = (b - start) / rate;
  lo = std::max(0.0, std::min(t1, t2));
  hi = std::min(t_max, std::max(t1, t2));
  return lo <= hi;
}

}  // namespace

bool ray_reaches_box(const VisibilityRaster& raster, const RayDirection& d, double range_cells, int col, int row,
                     const GridBox& box) {
  if (box.contains(col, row)) return true;
  bool found = false;
  march_ray(
      d, range_cells, col, row,
      [&](int c, int r) {
        if (!raster.contains(c, r)) return RayStep::kStop;
        if (box.contains(c, r)) {
          found = true;
          return RayStep::kStop;
        }
        if (raster.blocked(c, r) || moved_past(box, d, c, r)) return RayStep::kStop;
        return RayStep::kContinue;
      },
      [&](int c, int r) -> int64_t {
        return std::min(static_cast<int>(raster.skip[raster.index(c, r)]), gap_to(box, c, r)) - 1;
      });
  return found;
}

void cells_reaching_box(const VisibilityRaster& raster, const RayDirection& d, double range_cells, const GridBox& box,
                        std::vector<uint32_t>& out) {
  if (box.empty()) return;
  const double scale = static_cast<double>(RayDirection::kScale);
  const double dx = d.step_col * static_cast<double>(d.ax) / scale;  // per unit path length
  const double dy = d.step_row * static_cast<double>(d.ay) / scale;
  const double t_max = range_cells > 0 ? range_cells + 2 * kMargin_cells : std::numeric_limits<double>::infinity();
  // The box as a closed square region in cell coordinates (cell (c, r) is [c, c+1] x [r, r+1]).
  const double x0 = box.col_min - kMargin_cells;
  const double x1 = box.col_max + 1 + kMargin_cells;
  const double y0 = box.row_min - kMargin_cells;
  const double y1 = box.row_max + 1 + kMargin_cells;
  const double limit = 1e9;
  for (int row = 0; row < raster.height; ++row) {
    double lo = 0.0;
    double hi = 0.0;
    // Rays start at cell centres; which t bring this row's rays into the box's rows?
    if (!parameter_interval(row + 0.5, dy, y0, y1, t_max, lo, hi)) continue;
    // Start points p with p + t (dx, dy) in the box for some t in [lo, hi]: p.x in
    // [x0 - t dx, x1 - t dx]. Rows are visited top to bottom, so the output stays sorted.
    const double shift_lo = dx == 0.0 ? 0.0 : std::min(lo * dx, hi * dx);
    const double shift_hi = dx == 0.0 ? 0.0 : std::max(lo * dx, hi * dx);
    const double x_min = std::clamp(x0 - shift_hi, -limit, limit);
    const double x_max = std::clamp(x1 - shift_lo, -limit, limit);
    const int c_first = std::max(0, static_cast<int>(std::ceil(x_min - 0.5)));
    const int c_last = std::min(raster.width - 1, static_cast<int>(std::floor(x_max - 0.5)));
    for (int col = c_first; col <= c_last; ++col) {
      if (raster.blocked(col, row)) continue;
      if (ray_reaches_box(raster, d, range_cells, col, row, box)) {
        out.push_back(static_cast<uint32_t>(raster.index(col, row)));
      }
    }
  }
}

}  // namespace floorcue
