#pragma once

#include <optional>

#include "core/map/geometry.hpp"
#include "core/map/occupancy_grid.hpp"

namespace floorcue {

// Where a sign hangs when placed or dragged at a point: on a wall's face, facing the side the
// user pointed from.
struct SignPose {
  Point2 position{0, 0};
  double facing_rad = 0.0;
};

// Snaps `click` onto the face of the occupied cell nearest to it (within `reach_m`): the
// position is the click's foot on that face (so the sign lies where lint's FC703 looks for a
// wall behind it and free floor in front), the facing points from the wall to the free cell
// beside that face. A click on a wall goes to the face of that wall nearest to it that has free
// floor in front. None when no such face is within `reach_m`.
[[nodiscard]] std::optional<SignPose> snap_sign_to_wall(const OccupancyGrid& grid, const Point2& click,
                                                        double reach_m = 0.5);

}  // namespace floorcue
