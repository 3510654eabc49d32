#pragma once

#include <algorithm>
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

// The march of one direction, unrolled once: every ray of a direction starts at a cell centre,
// so the sequence of steps (x, y or through a corner) is the same from every start cell, and
// only the start differs. A step ends in the state cell n vertical-edge and m horizontal-edge
// crossings from the start; a corner step first visits the two cells beside the corner,
// (n, m-1) then (n-1, m), as march_ray does. Marching a precomputed path saves the crossing
// arithmetic of every step and the division of every jump: a jump over a skip square of radius
// r is two table lookups, the first step whose state leaves the square.
struct RayPath {
  struct Step {
    int32_t offset = 0;  // of the state cell from the start, in a raster of the path's stride
    int32_t n = 0;       // crossings after this step
    int32_t m = 0;
    int32_t corner = 0;  // 1: a corner step
  };
  int32_t corner_a = 0;  // offsets of the two cells beside a corner from the step's state cell
  int32_t corner_b = 0;
  std::vector<Step> steps;  // in order; ends where march_ray ends for range (or at max_steps)
  // first_n[v]: the first step whose n is at least v (steps.size() when none), v = 0 ..
  // the last step's n + 1; first_m the same for m.
  std::vector<uint32_t> first_n;
  std::vector<uint32_t> first_m;
};

// The path of direction `d` up to `range_cells` (<= 0: unlimited, then at most max_steps
// steps) in a raster whose rows are `stride` cells apart.
[[nodiscard]] RayPath ray_path(const RayDirection& d, double range_cells, int max_steps, int stride);

// A raster's labels and skip field with a border of one blocked cell around them, so that a
// ray stops on the border instead of testing the grid's bounds at every cell. Label is the
// raster's CellLabel, or uint16_t when no label has a slot above 14 (a quarter of the memory
// the rays read); the blocked bit is then bit 15.
template <class Label>
struct BorderedRaster {
  static constexpr Label kBlocked = Label{1} << (8 * sizeof(Label) - 1);
  int stride = 0;  // width + 2
  std::vector<Label> labels;
  std::vector<uint8_t> skip;

  explicit BorderedRaster(const VisibilityRaster& raster)
      : stride(raster.width + 2),
        labels(static_cast<size_t>(stride) * static_cast<size_t>(raster.height + 2), kBlocked),
        skip(labels.size(), 0) {
    for (int row = 0; row < raster.height; ++row) {
      for (int col = 0; col < raster.width; ++col) {
        const CellLabel l = raster.labels[raster.index(col, row)];
        labels[index(col, row)] =
            static_cast<Label>(((l & kBlockedLabel) != 0 ? kBlocked : Label{0}) | static_cast<Label>(l & ~kBlockedLabel));
        skip[index(col, row)] = raster.skip[raster.index(col, row)];
      }
    }
  }
  [[nodiscard]] size_t index(int col, int row) const {
    return static_cast<size_t>(row + 1) * static_cast<size_t>(stride) + static_cast<size_t>(col + 1);
  }
};

// The union of the labels a ray from free cell (col, row) sees, the blocked bit cleared: the
// same cells, in the same order, as march_ray with the raster's skip field.
template <class Label>
[[nodiscard]] inline CellLabel cast_labels(const BorderedRaster<Label>& raster, const RayPath& path, int col, int row) {
  constexpr Label kBlocked = BorderedRaster<Label>::kBlocked;
  const Label* labels = raster.labels.data();
  const uint8_t* skip = raster.skip.data();
  const RayPath::Step* steps = path.steps.data();
  const auto count = static_cast<uint32_t>(path.steps.size());
  const int64_t last_n = static_cast<int64_t>(path.first_n.size()) - 1;
  const int64_t last_m = static_cast<int64_t>(path.first_m.size()) - 1;
  const auto start = static_cast<ptrdiff_t>(raster.index(col, row));
  ptrdiff_t at = start;
  Label seen = labels[at];
  int32_t n = 0;
  int32_t m = 0;
  uint32_t g = 0;
  for (;;) {
    const int r = skip[at] - 1;
    if (r >= 1) {
      g = std::min(path.first_n[static_cast<size_t>(std::min<int64_t>(n + r + 1, last_n))],
                   path.first_m[static_cast<size_t>(std::min<int64_t>(m + r + 1, last_m))]);
    }
    if (g >= count) break;
    const RayPath::Step& s = steps[g++];
    at = start + s.offset;
    if (s.corner != 0) {
      const Label beside = labels[at + path.corner_a] | labels[at + path.corner_b];
      seen |= beside;
      if ((beside & kBlocked) != 0) break;
    }
    const Label l = labels[at];
    seen |= l;
    if ((l & kBlocked) != 0) break;
    n = s.n;
    m = s.m;
  }
  return static_cast<CellLabel>(seen & static_cast<Label>(~kBlocked));
}

}  // namespace floorcue
