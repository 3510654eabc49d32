#pragma once

#include <optional>

#include <opencv2/core.hpp>

#include "core/map/geometry.hpp"
#include "core/map/occupancy_grid.hpp"

namespace floorcue {

// Where a door block sits in its wall (docs/cad-import.md, "Doors"). A door block draws the leaf
// and its swing, so its outline covers the opening and the swing area beside it; the door object
// of the semantic map is the opening itself: the gap between the two wall ends, as deep as the wall.
struct DoorGapOptions {
  double search_m = 0.5;             // how far beyond the block's outline wall ends are looked for
  double max_wall_thickness_m = 0.6; // a band of gap rows thicker than this is not a wall
  double min_width_ratio = 0.5;      // gap width / door width accepted, door width = the longer
  double max_width_ratio = 1.6;      //   side of the block's outline
};

// The opening in `walls` (CV_8U, frame-sized, 255 = wall) that the door whose block outline is
// `door_box_m` stands in: for a wall along x, the run of rows just as thick as the wall in which,
// seen from the middle of the outline, wall cells lie left and right at a gap width that suits the
// door; along y the same with columns. The gap's cells, as a rectangle in metres on cell edges;
// nullopt when no wall gap fits.
[[nodiscard]] std::optional<Rect> find_door_gap(const cv::Mat& walls, const OccupancyGrid& frame,
                                                const Rect& door_box_m, const DoorGapOptions& options = {});

}  // namespace floorcue
