#pragma once

#include <span>
#include <vector>

#include "core/map/occupancy_grid.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue {

// Mapped objects that a 2D LiDAR sees (ObjectClass::lidar_obstacle): cabinets, counters,
// sofas. A floor plan holds walls only; the paper's code paints its `storage` rectangles,
// grown by 3 px (0.15 m at 0.05 m/px), into the map before the distance transform of the
// beam-end model (Sec. III-C). floorcue does the same for every class the map marks.

// The reference's padding: 3 px at its 0.05 m per pixel.
inline constexpr double kDefaultLidarObstacleMarginM = 0.15;

// True when the object's class exists in `map` and is a LiDAR obstacle.
[[nodiscard]] bool is_lidar_obstacle(const SemanticMap& map, const Object& object);
// The normalized rectangles of the level's LiDAR obstacle objects; objects with a non-finite
// or empty rectangle are left out (lint reports them, FC201/FC202).
[[nodiscard]] std::vector<Rect> lidar_obstacle_rects(const SemanticMap& map, const Level& level);

// A copy of `grid` with every rectangle, grown by `margin_m` on each side, marked occupied
// (value 100): the cells whose centre lies in the grown rectangle, or the cell holding its
// centre when there is none. The margin does not cross walls: a grown cell is painted only
// when it connects (4-neighbours, through cells that are not occupied in `grid`, inside the
// grown rectangle) to a cell of the rectangle itself. A cabinet against a wall thus never
// leaks into the room behind it (the reference clips to the object's room instead).
[[nodiscard]] OccupancyGrid paint_lidar_obstacles(const OccupancyGrid& grid, std::span<const Rect> rects,
                                                  double margin_m);
// What the beam-end model measures distances to on `level` (loaded): its floor plan with the
// level's LiDAR obstacle objects painted in.
[[nodiscard]] OccupancyGrid lidar_obstacle_grid(const SemanticMap& map, const Level& level, double margin_m);

}  // namespace floorcue
