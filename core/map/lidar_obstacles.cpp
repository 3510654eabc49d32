#include "core/map/lidar_obstacles.hpp"

#include <algorithm>
#include <cmath>

namespace floorcue {

namespace {

constexpr int8_t kOccupiedValue = 100;

bool finite(const Rect& r) {
  return std::isfinite(r.x_min_m) && std::isfinite(r.y_min_m) && std::isfinite(r.x_max_m) &&
         std::isfinite(r.y_max_m);
}

Rect grown(const Rect& r, double margin_m) {
  return {r.x_min_m - margin_m, r.y_min_m - margin_m, r.x_max_m + margin_m, r.y_max_m + margin_m};
}

// Inclusive cell range [c0, c1] x [r0, r1] of the cells whose centre may lie in `r`, clipped.
struct Box {
  int c0, r0, c1, r1;
};
Box cell_box(const OccupancyGrid& g, const Rect& rect) {
  const Rect bounds = g.bounds();
  if (!rect.intersects(bounds)) return {0, 0, -1, -1};
  // Clipped first, so that far-away coordinates never overflow the cell indices.
  const Rect r{std::max(rect.x_min_m, bounds.x_min_m), std::max(rect.y_min_m, bounds.y_min_m),
               std::min(rect.x_max_m, bounds.x_max_m), std::min(rect.y_max_m, bounds.y_max_m)};
  const Eigen::Vector2i a = g.world_to_cell({r.x_min_m, r.y_max_m});
  const Eigen::Vector2i b = g.world_to_cell({r.x_max_m, r.y_min_m});
  return {std::max(0, a.x()), std::max(0, a.y()), std::min(g.width_px() - 1, b.x()),
          std::min(g.height_px() - 1, b.y())};
}

void paint_one(const OccupancyGrid& original, OccupancyGrid& out, const Rect& rect, double margin_m) {
  const Rect big = grown(rect, std::max(0.0, margin_m));
  const Box box = cell_box(original, big);
  if (box.c0 > box.c1 || box.r0 > box.r1) return;
  const int w = box.c1 - box.c0 + 1;
  const int h = box.r1 - box.r0 + 1;
  std::vector<uint8_t> seen(static_cast<size_t>(w) * static_cast<size_t>(h), 0);
  auto at = [&](int col, int row) -> uint8_t& {
    return seen[static_cast<size_t>(row - box.r0) * static_cast<size_t>(w) +
                static_cast<size_t>(col - box.c0)];
  };
  auto not_wall = [&](int col, int row) { return original.state(col, row) != CellState::kOccupied; };
  auto passable = [&](int col, int row) {
    return big.contains(original.cell_center(col, row)) && not_wall(col, row);
  };
  std::vector<Eigen::Vector2i> stack;
  bool any_core = false;
  for (int row = box.r0; row <= box.r1; ++row) {
    for (int col = box.c0; col <= box.c1; ++col) {
      if (!rect.contains(original.cell_center(col, row))) continue;
      any_core = true;
      if (passable(col, row)) {
        at(col, row) = 1;
        stack.emplace_back(col, row);
      }
    }
  }
  if (!any_core) {  // thinner than a cell: the cell holding its centre
    const Eigen::Vector2i c = original.world_to_cell(rect.center());
    if (c.x() >= box.c0 && c.x() <= box.c1 && c.y() >= box.r0 && c.y() <= box.r1 && not_wall(c.x(), c.y())) {
      at(c.x(), c.y()) = 1;
      stack.push_back(c);
    }
  }
  constexpr int kDc[4] = {1, -1, 0, 0};
  constexpr int kDr[4] = {0, 0, 1, -1};
  while (!stack.empty()) {
    const Eigen::Vector2i p = stack.back();
    stack.pop_back();
    out.set_value(p.x(), p.y(), kOccupiedValue);
    for (int k = 0; k < 4; ++k) {
      const int col = p.x() + kDc[k];
      const int row = p.y() + kDr[k];
      if (col < box.c0 || col > box.c1 || row < box.r0 || row > box.r1 || at(col, row) != 0) continue;
      if (!passable(col, row)) continue;
      at(col, row) = 1;
      stack.emplace_back(col, row);
    }
  }
}

}  // namespace

bool is_lidar_obstacle(const SemanticMap& map, const Object& object) {
  const ObjectClass* c = map.find_class(object.class_name);
  return c != nullptr && c->lidar_obstacle;
}

std::vector<Rect> lidar_obstacle_rects(const SemanticMap& map, const Level& level) {
  std::vector<Rect> out;
  for (const Object& o : level.objects) {
    if (!is_lidar_obstacle(map, o) || !finite(o.rect)) continue;
    const Rect n = o.rect.normalized();
    if (n.valid()) out.push_back(n);
  }
  return out;
}

OccupancyGrid paint_lidar_obstacles(const OccupancyGrid& grid, std::span<const Rect> rects, double margin_m) {
  OccupancyGrid out = grid;
  for (const Rect& r : rects) paint_one(grid, out, r, margin_m);
  return out;
}

OccupancyGrid lidar_obstacle_grid(const SemanticMap& map, const Level& level, double margin_m) {
  return paint_lidar_obstacles(level.floor_plan.grid, lidar_obstacle_rects(map, level), margin_m);
}

}  // namespace floorcue
