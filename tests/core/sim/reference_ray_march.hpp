#pragma once

#include <cmath>

#include "core/map/occupancy_grid.hpp"
#include "core/sim/ray_cast.hpp"

namespace floorcue::test {

// The plain reference the simulator's LiDAR is checked against: march in 1 mm steps until
// the first occupied cell (kNoReturn off the grid or beyond `max_range`).
inline double march_ray(const OccupancyGrid& g, const Point2& from, double angle, double max_range) {
  const Point2 dir(std::cos(angle), std::sin(angle));
  for (double r = 0.0; r <= max_range; r += 0.001) {
    const Eigen::Vector2i c = g.world_to_cell(from + r * dir);
    if (!g.contains(c.x(), c.y())) return sim::kNoReturn;
    if (g.state(c.x(), c.y()) == CellState::kOccupied) return r;
  }
  return sim::kNoReturn;
}

}  // namespace floorcue::test
