#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "core/visibility/visibility_raster.hpp"

namespace floorcue {

// Exact grid traversal of the rays of the visibility model (paper Sec. III-D).
//
// A ray starts at the centre of a free cell and runs in the direction of its bin. It visits
// every cell whose closed square it meets, in order: where it passes exactly through a cell
// corner, both cells beside the corner are visited before the diagonal one (so a ray cannot
// slip between two cells that touch at a corner). It stops after visiting a blocked cell, on
// leaving the grid, or, with a range, before a cell it enters farther than the range from the
// start. What it "sees" is the union of the labels of the cells it visited, the last (blocking)
// one included: an object drawn over a wall is seen.
//
// Arithmetic is integer: the direction is (cos, sin) scaled by 2^30 and rounded (an angular
// error below 1e-9 rad), and the ray's n-th crossing of a vertical cell edge and m-th crossing
// of a horizontal one are ordered by comparing (2n+1)*ay with (2m+1)*ax. A state after a jump
// (below) is therefore exactly the state single steps reach, so skipping is invisible in the
// results, which do not depend on how the skip field was computed.

struct RayDirection {
  static constexpr int64_t kScale = int64_t{1} << 30;
  int step_col = 0;  // column change per vertical-edge crossing: -1, 0 or +1
  int step_row = 0;  // row change per horizontal-edge crossing (rows grow downwards)
  int64_t ax = 0;    // |cos(angle)| * kScale, rounded
  int64_t ay = 0;    // |sin(angle)| * kScale, rounded
  // Path length in cells from the start to crossing number n is (2n+1) * half_x (or half_y).
  double half_x = std::numeric_limits<double>::infinity();
  double half_y = std::numeric_limits<double>::infinity();
};

// The directions of bins 0..bins-1: bin k points at world angle 2 pi k / bins (world y is up,
// so a positive sine moves to smaller rows).
[[nodiscard]] std::vector<RayDirection> ray_directions(int bins);

// How a march ends for the visitor: keep going or stop after this cell.
enum class RayStep { kContinue, kStop };

namespace ray_detail {
// Number of j >= 0 with (2j+1) * a < key (a > 0, key >= 0).
inline int64_t crossings_before(int64_t key, int64_t a) { return (key + a - 1) / a / 2; }
}  // namespace ray_detail

// Marches one ray from the centre of (col0, row0), which the caller has already looked at.
// `visit(col, row)` is called for every further cell in order, inside the grid or not, and
// returns kStop to end the ray (it must stop on cells outside the grid). `max_jump(col, row)`
// returns the largest square radius, at most skip - 1, that the ray may cross without visits:
// the cells there must not matter to the visitor. `range_cells` <= 0 means unlimited.
// Always inlined, so that the visitors' state lives in registers: out of line, the march
// reloaded their captures from memory at every cell (JMap build 0.67-0.74 s -> 0.60 s).
template <class Visit, class MaxJump>
[[gnu::always_inline]] inline void march_ray(const RayDirection& d, double range_cells, int col0, int row0,
                                             Visit&& visit, MaxJump&& max_jump) {
  const bool limited = range_cells > 0;
  int64_t n = 0;  // vertical-edge crossings done
  int64_t m = 0;  // horizontal-edge crossings done
  int col = col0;
  int row = row0;
  for (;;) {
    const int64_t r = max_jump(col, row);
    if (r >= 1) {
      // Jump to just before the ray leaves the square of radius r around (col, row).
      const bool via_x =
          d.step_row == 0 || (d.step_col != 0 && (2 * (n + r) + 1) * d.ay <= (2 * (m + r) + 1) * d.ax);
      if (via_x) {
        n += r;
        if (d.step_row != 0) m = ray_detail::crossings_before((2 * n + 1) * d.ay, d.ax);
      } else {
        m += r;
        if (d.step_col != 0) n = ray_detail::crossings_before((2 * m + 1) * d.ax, d.ay);
      }
      col = col0 + d.step_col * static_cast<int>(n);
      row = row0 + d.step_row * static_cast<int>(m);
    }
    const int64_t kx = (2 * n + 1) * d.ay;  // an axis the ray does not move along never wins
    const int64_t ky = (2 * m + 1) * d.ax;
    if (kx < ky) {
      if (limited && static_cast<double>(2 * n + 1) * d.half_x > range_cells) return;
      ++n;
      col += d.step_col;
      if (visit(col, row) == RayStep::kStop) return;
    } else if (ky < kx) {
      if (limited && static_cast<double>(2 * m + 1) * d.half_y > range_cells) return;
      ++m;
      row += d.step_row;
      if (visit(col, row) == RayStep::kStop) return;
    } else {
      // Through a corner: both cells beside it, then the diagonal one.
      if (limited && static_cast<double>(2 * n + 1) * d.half_x > range_cells) return;
      const bool stop_a = visit(col + d.step_col, row) == RayStep::kStop;
      const bool stop_b = visit(col, row + d.step_row) == RayStep::kStop;
      if (stop_a || stop_b) return;
      ++n;
      ++m;
      col += d.step_col;
      row += d.step_row;
      if (visit(col, row) == RayStep::kStop) return;
    }
  }
}

// The union of the labels a ray from free cell (col, row) sees, kBlockedLabel cleared.
[[nodiscard]] inline CellLabel cast_labels(const VisibilityRaster& raster, const RayDirection& d,
                                           double range_cells, int col, int row) {
  CellLabel seen = raster.labels[raster.index(col, row)];
  const CellLabel* labels = raster.labels.data();
  const uint8_t* skip = raster.skip.data();
  const int w = raster.width;
  const int h = raster.height;
  march_ray(
      d, range_cells, col, row,
      [&](int c, int r) {
        if (static_cast<unsigned>(c) >= static_cast<unsigned>(w) ||
            static_cast<unsigned>(r) >= static_cast<unsigned>(h)) {
          return RayStep::kStop;
        }
        const CellLabel l = labels[static_cast<size_t>(r) * static_cast<size_t>(w) + static_cast<size_t>(c)];
        seen |= l;
        return (l & kBlockedLabel) != 0 ? RayStep::kStop : RayStep::kContinue;
      },
      [&](int c, int r) -> int64_t {
        return skip[static_cast<size_t>(r) * static_cast<size_t>(w) + static_cast<size_t>(c)] - 1;
      });
  return seen & ~kBlockedLabel;
}

}  // namespace floorcue
