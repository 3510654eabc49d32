#include "core/signs/sign_placement.hpp"

#include <cmath>
#include <optional>

#include "core/signs/sign_reading.hpp"

namespace floorcue {

namespace {

bool free_at(const OccupancyGrid& grid, const Point2& p) {
  const Eigen::Vector2i c = grid.world_to_cell(p);
  return grid.is_free(c.x(), c.y());
}

// Walks from `start` (free) along `dir` until the next step is not free; the sign sits on that
// wall's surface. None if `start` is not free or no wall comes within `reach_m`.
std::optional<Point2> wall_surface(const OccupancyGrid& grid, const Point2& start, const Point2& dir, double reach_m) {
  if (!free_at(grid, start)) return std::nullopt;
  const double step = 0.25 * grid.resolution_m_per_px();
  for (double s = step; s <= reach_m; s += step) {
    const Point2 p = start + dir * s;
    if (!free_at(grid, p)) return Point2(start + dir * (s - 0.5 * step));
  }
  return std::nullopt;
}

// Whether the door rectangle touches the room: a point just beyond its middle on one of its
// two long sides lies in the room's region. Returns the unit normal pointing into the room.
std::optional<Point2> into_room(const Rect& door, const Room& room) {
  const Point2 c = door.center();
  const bool wide = (door.x_max_m - door.x_min_m) >= (door.y_max_m - door.y_min_m);
  const Point2 n = wide ? Point2(0, 1) : Point2(1, 0);
  const double half = wide ? 0.5 * (door.y_max_m - door.y_min_m) : 0.5 * (door.x_max_m - door.x_min_m);
  for (const double sign : {1.0, -1.0}) {
    if (contains(room.region, c + sign * (half + 0.1) * n)) return Point2(sign * n);
  }
  return std::nullopt;
}

}  // namespace

SignPlacement place_door_signs(const SemanticMap& map, size_t level_index, const std::string& door_class,
                               double offset_m, const SignReadingConfig& reading) {
  SignPlacement out;
  const Level& level = map.levels.at(level_index);
  const OccupancyGrid& grid = level.floor_plan.grid;
  int next_id = map.next_sign_id();
  for (const Room& room : level.rooms) {
    if (room.name.empty() || room.region.size() < 3) continue;
    if (room.category == "corridor") continue;  // its doors lead into the rooms that have signs
    const bool has_sign = std::any_of(level.signs.begin(), level.signs.end(),
                                      [&](const Sign& s) { return s.room_id == room.id; });
    if (has_sign) continue;
    bool door_found = false;
    std::optional<Sign> sign;
    for (const Object& door : level.objects) {
      if (door.class_name != door_class) continue;
      const std::optional<Point2> n = into_room(door.rect, room);
      if (!n) continue;
      door_found = true;
      const Point2 along(-n->y(), n->x());
      const double half_width = std::abs(along.x()) * 0.5 * (door.rect.x_max_m - door.rect.x_min_m) +
                                std::abs(along.y()) * 0.5 * (door.rect.y_max_m - door.rect.y_min_m);
      const double half_depth = std::abs(n->x()) * 0.5 * (door.rect.x_max_m - door.rect.x_min_m) +
                                std::abs(n->y()) * 0.5 * (door.rect.y_max_m - door.rect.y_min_m);
      // Outside the room, beside the door: step back from the wall and walk up to it. Of the
      // two sides, the one the sign is readable from more of (not a corner by a side wall).
      size_t best_cells = 0;
      for (const double side : {1.0, -1.0}) {
        const Point2 start = door.rect.center() + along * side * (half_width + offset_m) - *n * (half_depth + 0.3);
        const std::optional<Point2> at = wall_surface(grid, start, *n, 0.6);
        if (!at) continue;
        const Sign candidate{next_id, room.id, "", *at, std::atan2(-n->y(), -n->x())};
        const size_t cells = readable_cells(grid, candidate, reading).size();
        if (!sign || cells > best_cells) {
          sign = candidate;
          best_cells = cells;
        }
      }
      if (sign) break;
    }
    if (sign) {
      out.placed.push_back(*sign);
      ++next_id;
    } else {
      out.skipped.push_back(room.name + (door_found ? ": no wall beside its door" : ": no door touches its region"));
    }
  }
  return out;
}

}  // namespace floorcue
