// FC206, FC310: LiDAR obstacle objects (ObjectClass::lidar_obstacle) are painted into the
// floor plan for the beam-end model (paper Sec. III-C; the paper's code paints its storage
// rectangles). Where a painted obstacle closes a door gap or cuts a room off, the rectangle
// is drawn wrong (or the margin is too wide): the robot really drives there.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/lint/lint_rule.hpp"
#include "core/lint/rules.hpp"
#include "core/map/lidar_obstacles.hpp"

namespace floorcue::lint_rules_detail {

namespace {

struct Obstacle {
  size_t index;  // into Level::objects
  Rect painted;  // normalized, grown by the margin
};

std::string who(const Object& o) { return "object " + std::to_string(o.id) + " (" + o.class_name + ")"; }

bool usable(const Rect& r) {
  return std::isfinite(r.x_min_m + r.y_min_m + r.x_max_m + r.y_max_m) && r.normalized().valid();
}

// Gap between two rectangles (0 when they touch or overlap).
double gap_m(const Rect& a, const Rect& b) {
  const double dx = std::max({0.0, a.x_min_m - b.x_max_m, b.x_min_m - a.x_max_m});
  const double dy = std::max({0.0, a.y_min_m - b.y_max_m, b.y_min_m - a.y_max_m});
  return std::hypot(dx, dy);
}

bool any_set(const cv::Mat& mask, const CellBox& box) {
  for (int r = box.r0; r <= box.r1; ++r) {
    const auto* row = mask.ptr<uint8_t>(r);
    for (int c = box.c0; c <= box.c1; ++c) {
      if (row[c] != 0) return true;
    }
  }
  return false;
}

FindingPlace object_place(const LevelContext& level, size_t index) {
  const Object& o = level.level().objects[index];
  return {level.index(), std::nullopt, o.id, object_pointer(static_cast<size_t>(level.index()), index),
          o.rect.normalized().center()};
}

// FC206: an obstacle whose grown rectangle covers the middle of a door's, or a door whose
// rectangle holds a cell where the robot fits without the obstacles and none with them; then
// the obstacles near it (closer than robot_width_m) are named. A cabinet standing beside a
// door, whose margin touches a corner of the door's rectangle, is not a finding.
void check_doors(LevelContext& level, const std::vector<Obstacle>& obstacles, const cv::Mat& fits_after,
                 const LintConfig& config, FindingSink& sink) {
  const std::vector<Object>& objects = level.level().objects;
  const auto& doors = config.door_classes;
  for (const Object& door : objects) {
    if (std::find(doors.begin(), doors.end(), door.class_name) == doors.end() || !usable(door.rect)) continue;
    const Rect gap = door.rect.normalized();
    const CellBox cells = level.cells_touching(gap);
    const bool blocked = !cells.empty() && any_set(level.fits_mask(), cells) && !any_set(fits_after, cells);
    for (const Obstacle& o : obstacles) {
      const Object& obj = objects[o.index];
      if (obj.id == door.id) continue;
      if (o.painted.contains(gap.center())) {
        sink.add(rule::kObstacleClosesDoor,
                 who(obj) + ", a LiDAR obstacle grown by " + metres(config.lidar_obstacle_margin_m) +
                     ", lies across the gap of door " + std::to_string(door.id),
                 object_place(level, o.index));
      } else if (blocked && gap_m(o.painted, gap) < config.robot_width_m) {
        sink.add(rule::kObstacleClosesDoor,
                 who(obj) + ", a LiDAR obstacle grown by " + metres(config.lidar_obstacle_margin_m) +
                     ", leaves the robot (robot_width_m " + metres(config.robot_width_m) +
                     ") no way through door " + std::to_string(door.id),
                 object_place(level, o.index));
      }
    }
  }
}

// FC310: rooms whose main part (the largest area where the robot fits) reaches another room
// without the obstacles but not with them. A pocket behind a cabinet is no finding; a
// cabinet that leaves a passage too narrow for the robot is, even when a sliver of the room
// at the door still connects.
void check_rooms(LevelContext& level, const std::vector<Obstacle>& obstacles, const cv::Mat& fits_after,
                 FindingSink& sink) {
  const std::vector<RoomReach> before = room_reach(level, level.fits_mask(), true);
  const std::vector<RoomReach> after = room_reach(level, fits_after, true);
  const std::vector<Room>& rooms = level.level().rooms;
  for (size_t r = 0; r < rooms.size(); ++r) {
    if (before[r] != RoomReach::kLinked || after[r] == RoomReach::kLinked) continue;
    std::string ids;
    int n = 0;
    for (const Obstacle& o : obstacles) {
      const auto in = level.rooms_in(level.cells_touching(o.painted));
      if (std::none_of(in.begin(), in.end(), [&](const auto& rc) { return rc.first == static_cast<int>(r); }))
        continue;
      ids += (n++ > 0 ? ", " : "") + std::to_string(level.level().objects[o.index].id);
    }
    const std::string by = n == 0 ? "LiDAR obstacle objects"
                                  : (n == 1 ? "LiDAR obstacle object " : "LiDAR obstacle objects ") + ids;
    sink.add(rule::kObstacleCutsOffRoom,
             room_label(rooms[r]) +
                 (after[r] == RoomReach::kNoSpace ? " has no place left for the robot"
                                                  : " is cut off from every other room") +
                 " once " + by + (n == 1 ? " is" : " are") + " painted into the floor plan",
             room_place(level, r));
  }
}

}  // namespace

void check_obstacles(const SemanticMap& map, LevelContext& level, const LintConfig& config,
                     FindingSink& sink) {
  const bool doors_on = sink.enabled(rule::kObstacleClosesDoor);
  const bool rooms_on = sink.enabled(rule::kObstacleCutsOffRoom);
  if (!level.has_grid() || (!doors_on && !rooms_on)) return;
  const std::vector<Object>& objects = level.level().objects;
  std::vector<Obstacle> obstacles;
  std::vector<Rect> rects;
  const double margin = std::max(0.0, config.lidar_obstacle_margin_m);
  for (size_t i = 0; i < objects.size(); ++i) {
    if (!is_lidar_obstacle(map, objects[i]) || !usable(objects[i].rect)) continue;
    const Rect n = objects[i].rect.normalized();
    rects.push_back(n);
    obstacles.push_back(
        {i, {n.x_min_m - margin, n.y_min_m - margin, n.x_max_m + margin, n.y_max_m + margin}});
  }
  if (obstacles.empty()) return;
  const OccupancyGrid painted = paint_lidar_obstacles(level.grid(), rects, margin);
  const cv::Mat fits_after =
      robot_fits_mask(free_mask_of(painted), config.robot_width_m, painted.resolution_m_per_px());
  if (doors_on) check_doors(level, obstacles, fits_after, config, sink);
  if (rooms_on) check_rooms(level, obstacles, fits_after, sink);
}

}  // namespace floorcue::lint_rules_detail
