#include "core/cad/cad_doors.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace floorcue {

namespace {

// The search in "scan" coordinates: `along` runs along the wall, `across` through it. For a wall
// along x, along = column and across = row; for a wall along y they swap.
struct Scan {
  std::function<bool(int along, int across)> wall;  // out of range = not a wall
  int along_lo, along_hi, across_lo, across_hi;      // the door outline, in cells (inclusive)
  int along_mid;
};

struct GapRow {
  int across;
  int lo;  // last wall cell before the gap
  int hi;  // first wall cell after it
};

struct Band {
  int across_lo, across_hi, lo, hi;
  double score;
};

std::vector<GapRow> gap_rows(const Scan& s, int reach, int min_gap, int max_gap) {
  std::vector<GapRow> rows;
  for (int a = s.across_lo - reach; a <= s.across_hi + reach; ++a) {
    if (s.wall(s.along_mid, a)) continue;
    int lo = s.along_mid;
    while (lo >= s.along_lo - reach && !s.wall(lo, a)) --lo;
    int hi = s.along_mid;
    while (hi <= s.along_hi + reach && !s.wall(hi, a)) ++hi;
    const int gap = hi - lo - 1;
    if (lo >= s.along_lo - reach && hi <= s.along_hi + reach && gap >= min_gap && gap <= max_gap)
      rows.push_back({a, lo, hi});
  }
  return rows;
}

// Runs of consecutive rows whose wall ends agree within a cell; the best-scoring one that is no
// thicker than a wall: gap width near the door width, near the door outline.
std::optional<Band> best_band(const Scan& s, const std::vector<GapRow>& rows, int door_cells, int max_thick) {
  std::optional<Band> best;
  size_t k = 0;
  while (k < rows.size()) {
    size_t e = k + 1;
    while (e < rows.size() && rows[e].across == rows[e - 1].across + 1 && std::abs(rows[e].lo - rows[k].lo) <= 1 &&
           std::abs(rows[e].hi - rows[k].hi) <= 1)
      ++e;
    Band b{rows[k].across, rows[e - 1].across, rows[k].lo, rows[k].hi, 0.0};
    for (size_t i = k; i < e; ++i) {
      b.lo = std::max(b.lo, rows[i].lo);
      b.hi = std::min(b.hi, rows[i].hi);
    }
    const int distance = std::max({0, s.across_lo - b.across_hi, b.across_lo - s.across_hi});
    b.score = std::abs((b.hi - b.lo - 1) - door_cells) / static_cast<double>(door_cells) +
              0.5 * distance / static_cast<double>(door_cells);
    if (b.across_hi - b.across_lo + 1 <= max_thick && (!best || b.score < best->score)) best = b;
    k = e;
  }
  return best;
}

}  // namespace

std::optional<Rect> find_door_gap(const cv::Mat& walls, const OccupancyGrid& frame, const Rect& door_box_m,
                                  const DoorGapOptions& options) {
  const double res = frame.resolution_m_per_px();
  const Rect box = door_box_m.normalized();
  // Cells overlapped by the outline: columns c0..c1, rows r0..r1 (row 0 = top).
  const Eigen::Vector2d lo_px = frame.world_to_pixel({box.x_min_m, box.y_max_m});
  const Eigen::Vector2d hi_px = frame.world_to_pixel({box.x_max_m, box.y_min_m});
  const int c0 = static_cast<int>(std::floor(lo_px.x()));
  const int r0 = static_cast<int>(std::floor(lo_px.y()));
  const int c1 = std::max(c0, static_cast<int>(std::ceil(hi_px.x())) - 1);
  const int r1 = std::max(r0, static_cast<int>(std::ceil(hi_px.y())) - 1);
  const auto at = [&](int col, int row) {
    return col >= 0 && row >= 0 && col < walls.cols && row < walls.rows && walls.at<uint8_t>(row, col) != 0;
  };
  const int reach = static_cast<int>(std::ceil(options.search_m / res));
  const int max_thick = std::max(1, static_cast<int>(std::floor(options.max_wall_thickness_m / res)));
  const int door_cells = std::max(1, static_cast<int>(std::lround(std::max(box.width_m(), box.height_m()) / res)));
  const int min_gap = static_cast<int>(std::floor(options.min_width_ratio * door_cells));
  const int max_gap = static_cast<int>(std::ceil(options.max_width_ratio * door_cells));

  const Scan along_x{[&](int a, int b) { return at(a, b); }, c0, c1, r0, r1, (c0 + c1) / 2};
  const Scan along_y{[&](int a, int b) { return at(b, a); }, r0, r1, c0, c1, (r0 + r1) / 2};
  const auto bx = best_band(along_x, gap_rows(along_x, reach, min_gap, max_gap), door_cells, max_thick);
  const auto by = best_band(along_y, gap_rows(along_y, reach, min_gap, max_gap), door_cells, max_thick);
  if (!bx && !by) return std::nullopt;
  const bool use_x = bx && (!by || bx->score <= by->score);
  const Band& b = use_x ? *bx : *by;
  // Gap cells: along lo+1 .. hi-1, across across_lo .. across_hi.
  const int col_lo = use_x ? b.lo + 1 : b.across_lo;
  const int col_hi = use_x ? b.hi - 1 : b.across_hi;
  const int row_lo = use_x ? b.across_lo : b.lo + 1;
  const int row_hi = use_x ? b.across_hi : b.hi - 1;
  const Point2 top_left = frame.corner(col_lo, row_lo);
  const Point2 bottom_right = frame.corner(col_hi + 1, row_hi + 1);
  return Rect{top_left.x(), bottom_right.y(), bottom_right.x(), top_left.y()};
}

}  // namespace floorcue
