#include "core/sim/route.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <queue>

#include "core/localization/distance_field.hpp"

namespace floorcue::sim {

namespace {

// Every cell that is not free is an obstacle for the robot (unknown space too).
OccupancyGrid obstacles_of(const OccupancyGrid& g) {
  OccupancyGrid o = g;
  for (int row = 0; row < g.height_px(); ++row) {
    for (int col = 0; col < g.width_px(); ++col) {
      if (!g.is_free(col, row)) o.set_value(col, row, 100);
    }
  }
  return o;
}

}  // namespace

RoutePlanner::RoutePlanner(const OccupancyGrid& grid, double radius_m) : grid_(grid), radius_m_(radius_m) {
  const DistanceField edt = DistanceField::build(obstacles_of(grid), EdtObstacles::kOccupied);
  const int w = grid.width_px(), h = grid.height_px();
  clearance_m_.assign(static_cast<size_t>(w) * static_cast<size_t>(h), 0.0F);
  component_.assign(clearance_m_.size(), -1);
  for (int row = 0; row < h; ++row) {
    for (int col = 0; col < w; ++col) {
      // The distance field measures centre to centre; an obstacle cell's edge is half a cell nearer.
      const float d = edt.distance_m(col, row) - static_cast<float>(grid.resolution_m_per_px() / 2);
      clearance_m_[grid.index(col, row)] = grid.is_free(col, row) ? d : 0.0F;
    }
  }
  int label = 0;
  for (size_t start = 0; start < component_.size(); ++start) {
    if (component_[start] >= 0 || static_cast<double>(clearance_m_[start]) < radius_m_) continue;
    std::vector<size_t> stack = {start};
    component_[start] = label;
    while (!stack.empty()) {
      const size_t i = stack.back();
      stack.pop_back();
      drivable_cells_.push_back(static_cast<int>(i));
      const int col = static_cast<int>(i % static_cast<size_t>(w)),
                row = static_cast<int>(i / static_cast<size_t>(w));
      for (const auto& [dc, dr] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        if (!grid.contains(col + dc, row + dr)) continue;
        const size_t n = grid.index(col + dc, row + dr);
        if (component_[n] < 0 && static_cast<double>(clearance_m_[n]) >= radius_m_) {
          component_[n] = label;
          stack.push_back(n);
        }
      }
    }
    ++label;
  }
  std::sort(drivable_cells_.begin(), drivable_cells_.end());
}

int RoutePlanner::cell(const Point2& p) const {
  const Eigen::Vector2i c = grid_.world_to_cell(p);
  return grid_.contains(c.x(), c.y()) ? static_cast<int>(grid_.index(c.x(), c.y())) : -1;
}

bool RoutePlanner::drivable(const Point2& p) const {
  const int i = cell(p);
  return i >= 0 && component_[static_cast<size_t>(i)] >= 0;
}

std::optional<Point2> RoutePlanner::nearest_drivable(const Point2& p, double max_distance_m) const {
  if (drivable(p)) return p;
  const Eigen::Vector2i c = grid_.world_to_cell(p);
  const int reach = static_cast<int>(std::ceil(max_distance_m / grid_.resolution_m_per_px()));
  std::optional<Point2> best;
  double best_d = max_distance_m;
  for (int dr = -reach; dr <= reach; ++dr) {
    for (int dc = -reach; dc <= reach; ++dc) {
      if (!grid_.contains(c.x() + dc, c.y() + dr)) continue;
      if (component_[grid_.index(c.x() + dc, c.y() + dr)] < 0) continue;
      const Point2 q = grid_.cell_center(c.x() + dc, c.y() + dr);
      const double d = (q - p).norm();
      if (d <= best_d) {  // ties: the first in row-major order, so the choice is deterministic
        if (!best || d < best_d) best = q;
        best_d = d;
      }
    }
  }
  return best;
}

bool RoutePlanner::segment_drivable(const Point2& a, const Point2& b) const {
  const double len = (b - a).norm();
  const double step = grid_.resolution_m_per_px() / 2;
  for (double s = 0.0; s <= len; s += step) {
    if (!drivable(a + (b - a) * (len > 0 ? s / len : 0.0))) return false;
  }
  return drivable(b);
}

std::optional<std::vector<Point2>> RoutePlanner::plan(const Point2& from, const Point2& to) const {
  const int s = cell(from), t = cell(to);
  if (s < 0 || t < 0 || component_[static_cast<size_t>(s)] < 0 ||
      component_[static_cast<size_t>(s)] != component_[static_cast<size_t>(t)]) {
    return std::nullopt;
  }
  const int w = grid_.width_px();
  const double res = grid_.resolution_m_per_px();
  std::vector<double> g(component_.size(), std::numeric_limits<double>::infinity());
  std::vector<int> parent(component_.size(), -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const Point2 goal = grid_.cell_center(t % w, t / w);
  auto heuristic = [&](int i) { return (grid_.cell_center(i % w, i / w) - goal).norm(); };
  g[static_cast<size_t>(s)] = 0.0;
  open.push({heuristic(s), s});
  while (!open.empty()) {
    const auto [f, i] = open.top();
    open.pop();
    if (i == t) break;
    if (f - heuristic(i) > g[static_cast<size_t>(i)] + 1e-9) continue;  // stale entry
    const int col = i % w, row = i / w;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        if ((dr == 0 && dc == 0) || !grid_.contains(col + dc, row + dr)) continue;
        const int n = static_cast<int>(grid_.index(col + dc, row + dr));
        if (component_[static_cast<size_t>(n)] < 0) continue;
        // Keep a metre from walls where there is room: steps near walls cost up to 3x.
        const auto clearance = static_cast<double>(clearance_m_[static_cast<size_t>(n)]);
        const double penalty = 1.0 + 2.0 * std::max(0.0, 1.0 - clearance) / 1.0;
        const double cost =
            g[static_cast<size_t>(i)] + res * ((dr != 0 && dc != 0) ? std::numbers::sqrt2 : 1.0) * penalty;
        if (cost < g[static_cast<size_t>(n)]) {
          g[static_cast<size_t>(n)] = cost;
          parent[static_cast<size_t>(n)] = i;
          open.push({cost + heuristic(n), n});
        }
      }
    }
  }
  if (parent[static_cast<size_t>(t)] < 0 && s != t) return std::nullopt;
  std::vector<Point2> cells;
  for (int i = t; i >= 0; i = parent[static_cast<size_t>(i)]) {
    cells.push_back(grid_.cell_center(i % w, i / w));
    if (i == s) break;
  }
  std::reverse(cells.begin(), cells.end());
  cells.front() = from;
  cells.back() = to;
  // Shortcut: from each kept point, jump to the farthest point (up to 3 m on) reachable in a
  // straight drivable segment.
  std::vector<Point2> path = {cells.front()};
  size_t k = 0;
  while (k + 1 < cells.size()) {
    size_t best = k + 1;
    for (size_t j = k + 2; j < cells.size(); ++j) {
      if ((cells[j] - cells[k]).norm() > 3.0) break;
      if (segment_drivable(cells[k], cells[j])) best = j;
    }
    path.push_back(cells[best]);
    k = best;
  }
  return path;
}

std::optional<Point2> RoutePlanner::room_point(const Room& room, const Point2& near) const {
  const int from = cell(near);
  if (room.region.size() < 3 || from < 0 || component_[static_cast<size_t>(from)] < 0) return std::nullopt;
  const int want = component_[static_cast<size_t>(from)];
  const Rect box = bounding_box(room.region);
  const Eigen::Vector2i lo = grid_.world_to_cell({box.x_min_m, box.y_min_m});
  const Eigen::Vector2i hi = grid_.world_to_cell({box.x_max_m, box.y_max_m});
  // Clearance in steps of 0.1 m up to 0.5 m: beyond that a cell is not roomier, only off-centre.
  constexpr float kRoomy = 0.5F, kStep = 0.1F;
  std::optional<Point2> best;
  float best_clearance = 0.0F;
  double best_d = 0.0;
  for (int row = std::max(0, std::min(lo.y(), hi.y()));
       row <= std::min(grid_.height_px() - 1, std::max(lo.y(), hi.y())); ++row) {
    for (int col = std::max(0, std::min(lo.x(), hi.x()));
         col <= std::min(grid_.width_px() - 1, std::max(lo.x(), hi.x())); ++col) {
      const size_t i = grid_.index(col, row);
      if (component_[i] != want) continue;
      const Point2 p = grid_.cell_center(col, row);
      if (!contains(room.region, p)) continue;
      const float c = std::floor(std::min(clearance_m_[i], kRoomy) / kStep);
      const double d = (p - box.center()).norm();
      if (!best || c > best_clearance || (c == best_clearance && d < best_d)) {
        best = p;
        best_clearance = c;
        best_d = d;
      }
    }
  }
  return best;
}

std::optional<Point2> RoutePlanner::random_point(Rng& rng, const Level& level,
                                                 const std::optional<Point2>& near,
                                                 const std::optional<int>& avoid_room) const {
  if (drivable_cells_.empty()) return std::nullopt;
  int want = -1;
  if (near) {
    const int c = cell(*near);
    if (c < 0 || component_[static_cast<size_t>(c)] < 0) return std::nullopt;
    want = component_[static_cast<size_t>(c)];
  }
  const int w = grid_.width_px();
  // Rejection sampling: a room first (so that small rooms are visited as often as big
  // corridors), then a cell in it.
  for (int attempt = 0; attempt < 2000; ++attempt) {
    const int i = drivable_cells_[rng.below(drivable_cells_.size())];
    if (want >= 0 && component_[static_cast<size_t>(i)] != want) continue;
    const Point2 p = grid_.cell_center(i % w, i / w);
    if (level.rooms.empty()) return p;
    const std::vector<int> rooms = level.rooms_at(p);
    if (rooms.empty() || (avoid_room && rooms.front() == *avoid_room && attempt < 1000)) continue;
    // Accept a room's cell with probability ~ 1 / area so that every room is as likely.
    const Room* room = level.find_room(rooms.front());
    const double area = room != nullptr ? std::abs(signed_area(room->region)) : 1.0;
    if (attempt < 1500 && rng.uniform() > std::min(1.0, 10.0 / std::max(area, 1.0))) continue;
    return p;
  }
  return std::nullopt;
}

std::vector<Pose2> follow_path(const std::vector<Point2>& path, double start_yaw_rad, double speed_mps,
                               double turn_rate_rad_s, double dt_s) {
  std::vector<Pose2> out;
  if (path.empty()) return out;
  // Arc-length parametrisation of the polyline.
  std::vector<double> s = {0.0};
  for (size_t i = 1; i < path.size(); ++i) s.push_back(s.back() + (path[i] - path[i - 1]).norm());
  auto at = [&](double arc) {
    arc = std::clamp(arc, 0.0, s.back());
    const size_t i = static_cast<size_t>(std::upper_bound(s.begin(), s.end(), arc) - s.begin());
    if (i >= s.size()) return path.back();
    const double seg = s[i] - s[i - 1];
    return seg > 0 ? Point2(path[i - 1] + (path[i] - path[i - 1]) * ((arc - s[i - 1]) / seg)) : path[i];
  };
  double arc = 0.0;
  double yaw = start_yaw_rad;
  Point2 p = path.front();
  out.push_back({p.x(), p.y(), wrap_angle(yaw)});
  const double kLookahead = 0.5;
  while (arc < s.back() - 1e-9) {
    const Point2 ahead = at(arc + kLookahead);
    const Point2 d = ahead - p;
    const double heading = d.norm() > 1e-6 ? std::atan2(d.y(), d.x()) : yaw;
    const double err = wrap_angle(heading - yaw);
    yaw += std::clamp(err, -turn_rate_rad_s * dt_s, turn_rate_rad_s * dt_s);
    const double factor = std::abs(err) > std::numbers::pi / 3 ? 0.0 : std::cos(err * 1.5);
    arc = std::min(s.back(), arc + speed_mps * factor * dt_s);
    p = at(arc);
    out.push_back({p.x(), p.y(), wrap_angle(yaw)});
  }
  return out;
}

}  // namespace floorcue::sim
