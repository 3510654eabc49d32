#pragma once

#include <limits>

#include "core/map/geometry.hpp"
#include "core/map/occupancy_grid.hpp"

namespace floorcue::sim {

inline constexpr double kNoReturn = std::numeric_limits<double>::quiet_NaN();

// Exact grid traversal (Amanatides & Woo) from `from` along `angle_rad`: the distance to where
// the ray enters the first occupied cell, or kNoReturn when it leaves the grid or goes
// farther than `max_range_m` first. Free and unknown cells let the ray pass. A ray that
// starts in an occupied cell returns 0.
[[nodiscard]] double cast_ray(const OccupancyGrid& grid, const Point2& from, double angle_rad,
                              double max_range_m);

// Distance along the ray from `from` in direction `dir` (unit) to a disc, or +infinity.
[[nodiscard]] double ray_disc_distance(const Point2& from, const Point2& dir, const Point2& centre,
                                       double radius_m);

}  // namespace floorcue::sim
