#include "core/cad/cad_doors.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <set>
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

namespace {

constexpr double kSwingPi = 3.14159265358979323846;

struct SwingArc {
  const CadEntity* entity = nullptr;
  Point2 centre = Point2::Zero();
  Point2 ends[2] = {Point2::Zero(), Point2::Zero()};
  double radius = 0.0;
  double sweep_deg = 0.0;
};

// A candidate single leaf: which arc end the leaf (or nothing) reaches, where it closes.
struct SwingLeaf {
  size_t arc = 0;
  int open_end = -1;  // index into SwingArc::ends
  std::vector<const CadEntity*> leaves;
  std::optional<Point2> jamb;
};

bool swing_is_straight(const CadEntity& e) {
  return (e.type == CadEntityType::kLine || e.type == CadEntityType::kPolyline) && !e.paths.empty();
}

// The circle through the first, middle and last points of a tessellated arc (metres).
std::optional<SwingArc> swing_fit_arc(const CadEntity& e, double s) {
  if (e.type != CadEntityType::kArc || e.paths.size() != 1 || e.paths[0].size() < 3) return std::nullopt;
  const CadPath& p = e.paths[0];
  if (!std::all_of(p.begin(), p.end(), [](const Point2& q) { return q.allFinite(); })) return std::nullopt;
  const Point2 a = p.front() * s;
  const Point2 b = p[p.size() / 2] * s;
  const Point2 c = p.back() * s;
  const double d = 2.0 * (a.x() * (b.y() - c.y()) + b.x() * (c.y() - a.y()) + c.x() * (a.y() - b.y()));
  if (std::abs(d) < 1e-12) return std::nullopt;
  const double a2 = a.squaredNorm();
  const double b2 = b.squaredNorm();
  const double c2 = c.squaredNorm();
  const Point2 centre((a2 * (b.y() - c.y()) + b2 * (c.y() - a.y()) + c2 * (a.y() - b.y())) / d,
                      (a2 * (c.x() - b.x()) + b2 * (a.x() - c.x()) + c2 * (b.x() - a.x())) / d);
  SwingArc arc;
  arc.entity = &e;
  arc.centre = centre;
  arc.ends[0] = a;
  arc.ends[1] = c;
  arc.radius = (a - centre).norm();
  const auto angle = [&](const Point2& u, const Point2& v) {
    const Point2 x = u - centre;
    const Point2 y = v - centre;
    return std::atan2(std::abs(x.x() * y.y() - x.y() * y.x()), x.dot(y));
  };
  arc.sweep_deg = (angle(a, b) + angle(b, c)) * 180.0 / kSwingPi;
  return arc;
}

// Every vertex of the straight entities, in metres, with its entity.
struct SwingPoint {
  Point2 at;
  const CadEntity* entity;
};

std::vector<SwingPoint> swing_points(const std::vector<const CadEntity*>& linework, double s) {
  std::vector<SwingPoint> points;
  for (const CadEntity* e : linework) {
    if (!swing_is_straight(*e)) continue;
    for (const CadPath& path : e->paths)
      for (const Point2& p : path) points.push_back({p * s, e});
  }
  return points;
}

// Straight entities that could be the leaf (or a threshold line) of `arc`: every vertex within
// the swing's circle, one at the hinge, one at an arc end (returned in `end`).
std::vector<std::pair<const CadEntity*, int>> swing_leaves(const SwingArc& arc, const std::vector<const CadEntity*>& linework,
                                                           double s, double snap) {
  std::vector<std::pair<const CadEntity*, int>> out;
  for (const CadEntity* e : linework) {
    if (!swing_is_straight(*e) || e->paths.size() != 1 || e->paths[0].size() > 5) continue;
    bool at_hinge = false;
    int end = -1;
    bool inside = true;
    for (const Point2& q : e->paths[0]) {
      const Point2 p = q * s;
      const double from_centre = (p - arc.centre).norm();
      inside = inside && from_centre <= arc.radius + snap;
      at_hinge = at_hinge || from_centre <= snap;
      for (int k = 0; k < 2; ++k)
        if ((p - arc.ends[k]).norm() <= snap) end = k;
    }
    if (inside && at_hinge && end >= 0) out.emplace_back(e, end);
  }
  return out;
}

// The wall vertex nearest to `p` within `reach`, not on an excluded entity.
std::optional<Point2> swing_nearest(const std::vector<SwingPoint>& points, const Point2& p, double reach,
                                    const std::set<const CadEntity*>& excluded) {
  std::optional<Point2> best;
  double best_d = reach;
  for (const SwingPoint& q : points) {
    if (excluded.count(q.entity)) continue;
    const double d = (q.at - p).norm();
    if (d <= best_d) {
      best_d = d;
      best = q.at;
    }
  }
  return best;
}

// A single swing: hinged on a wall end; the leaf (or, without one, a wall end at the closing end)
// tells which arc end is the open one.
std::optional<SwingLeaf> swing_read(size_t index, const SwingArc& arc, const std::vector<const CadEntity*>& linework,
                                    const std::vector<SwingPoint>& points, double s, const DoorSwingOptions& o) {
  const double snap = o.snap_m + 0.05 * arc.radius;
  const double reach = o.jamb_reach_m + 0.1 * arc.radius;
  SwingLeaf leaf;
  leaf.arc = index;
  std::set<const CadEntity*> excluded{arc.entity};
  const auto candidates = swing_leaves(arc, linework, s, snap);
  for (const auto& [e, end] : candidates) {
    excluded.insert(e);
    leaf.leaves.push_back(e);
  }
  if (!swing_nearest(points, arc.centre, snap, excluded)) return std::nullopt;  // no wall end at the hinge
  // Which end is open: the one a leaf reaches and whose other end has a jamb, else any leaf's end.
  for (const auto& [e, end] : candidates) {
    const auto jamb = swing_nearest(points, arc.ends[1 - end], reach, excluded);
    if (jamb || leaf.open_end < 0) {
      leaf.open_end = end;
      leaf.jamb = jamb;
    }
    if (jamb) break;
  }
  if (leaf.open_end < 0) {  // no leaf drawn: the closing end is the one at a wall end
    const auto j0 = swing_nearest(points, arc.ends[0], reach, excluded);
    const auto j1 = swing_nearest(points, arc.ends[1], reach, excluded);
    if (j0.has_value() == j1.has_value()) return std::nullopt;
    leaf.open_end = j0 ? 1 : 0;
    leaf.jamb = j0 ? j0 : j1;
  }
  return leaf;
}

}  // namespace

std::vector<CadDoorSwing> find_door_swings(const std::vector<const CadEntity*>& linework, double s,
                                           const DoorSwingOptions& o) {
  std::vector<SwingArc> arcs;
  for (const CadEntity* e : linework) {
    if (e->in_block || e->annotation) continue;
    const auto arc = swing_fit_arc(*e, s);
    if (arc && arc->radius >= o.min_radius_m && arc->radius <= o.max_radius_m && arc->sweep_deg >= o.min_sweep_deg &&
        arc->sweep_deg <= o.max_sweep_deg)
      arcs.push_back(*arc);
  }
  const std::vector<SwingPoint> points = swing_points(linework, s);
  std::vector<SwingLeaf> singles;
  for (size_t i = 0; i < arcs.size(); ++i) {
    if (auto leaf = swing_read(i, arcs[i], linework, points, s, o)) singles.push_back(std::move(*leaf));
  }
  std::vector<CadDoorSwing> doors;
  std::vector<bool> used(singles.size(), false);
  for (size_t i = 0; i < singles.size(); ++i) {
    if (used[i]) continue;
    const SwingArc& a = arcs[singles[i].arc];
    const Point2 closing = a.ends[1 - singles[i].open_end];
    CadDoorSwing d{a.centre, closing, a.radius, a.sweep_deg, false, singles[i].jamb.has_value(),
                   a.entity->handle, {a.entity}};
    d.pieces.insert(d.pieces.end(), singles[i].leaves.begin(), singles[i].leaves.end());
    // The other leaf of a double door closes where this one does.
    for (size_t k = i + 1; k < singles.size() && !d.jamb_found; ++k) {
      const SwingArc& b = arcs[singles[k].arc];
      const double snap = o.snap_m + 0.05 * std::max(a.radius, b.radius);
      if (used[k] || (b.ends[1 - singles[k].open_end] - closing).norm() > snap) continue;
      used[k] = true;
      d.double_door = true;
      d.jamb_found = true;
      d.jamb_m = b.centre;
      d.pieces.push_back(b.entity);
      d.pieces.insert(d.pieces.end(), singles[k].leaves.begin(), singles[k].leaves.end());
    }
    if (!d.double_door && d.jamb_found) d.jamb_m = *singles[i].jamb;
    doors.push_back(std::move(d));
  }
  return doors;
}

}  // namespace floorcue
