#pragma once

#include <optional>
#include <vector>

#include "core/common/pose2.hpp"
#include "core/localization/random.hpp"
#include "core/map/geometry.hpp"
#include "core/map/occupancy_grid.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue::sim {

// Collision-free paths for a round robot: A* over the 8-connected free cells whose
// clearance (distance to the nearest cell that is not free) is at least the robot's radius,
// with a cost that keeps away from walls where there is room, then shortened by straight
// segments that keep the clearance.
class RoutePlanner {
 public:
  RoutePlanner(const OccupancyGrid& grid, double radius_m);

  [[nodiscard]] bool drivable(const Point2& p) const;
  // The centre of the drivable cell nearest to `p` within `max_distance_m`, or none.
  [[nodiscard]] std::optional<Point2> nearest_drivable(const Point2& p, double max_distance_m) const;
  // Waypoints from `from` to `to` (both included), or none when `to` cannot be reached.
  [[nodiscard]] std::optional<std::vector<Point2>> plan(const Point2& from, const Point2& to) const;
  // A drivable point: in a random room of `level` (when it has rooms) and connected to
  // `near` when given; none when there is no such point.
  [[nodiscard]] std::optional<Point2> random_point(Rng& rng, const Level& level,
                                                   const std::optional<Point2>& near,
                                                   const std::optional<int>& avoid_room) const;
  // Where a tour visits `room`: the drivable cell inside its region, connected to `near`, that
  // is nearest the middle of its bounding box among those with most room around them (clearance
  // up to 0.5 m); none when no drivable cell of the room is connected to `near`.
  [[nodiscard]] std::optional<Point2> room_point(const Room& room, const Point2& near) const;
  [[nodiscard]] const OccupancyGrid& grid() const { return grid_; }

 private:
  [[nodiscard]] int cell(const Point2& p) const;  // index or -1
  [[nodiscard]] bool segment_drivable(const Point2& a, const Point2& b) const;

  const OccupancyGrid& grid_;
  std::vector<float> clearance_m_;
  std::vector<int> component_;  // connected drivable region per cell, -1 = not drivable
  std::vector<int> drivable_cells_;
  double radius_m_;
};

// The true motion along a path at `speed_mps`: the robot (holonomic, like the paper's
// YouBot) turns towards a point 0.5 m ahead on the path at up to `turn_rate_rad_s`, and slows
// down while its heading is off (stops to turn beyond 60 degrees). Poses every `dt_s`.
[[nodiscard]] std::vector<Pose2> follow_path(const std::vector<Point2>& path, double start_yaw_rad,
                                             double speed_mps, double turn_rate_rad_s, double dt_s);

}  // namespace floorcue::sim
