#pragma once

#include <opencv2/core.hpp>

#include "core/lint/lint_context.hpp"

namespace floorcue {

// The plain ray check behind FC205, standing in until the visibility maps (core/visibility/)
// offer a per-object query restricted to the cells the robot can take.
//
// Lines of sight are symmetric, so rays are cast from the object instead of towards it: from
// each free cell of the object's cell box grown by one cell (at most `max_start_cells`,
// evenly sampled), `directions` rays step half a cell at a time while the cell is free (paper
// Sec. III-D: a ray may not cross an occupied or unknown cell). The object is visible when a
// ray meets a cell where the robot fits, within `max_range_px` (0 = unlimited).
// Approximation: rays leave from cell centres at a fixed angular step (default 2.5 degrees),
// so an opening narrower than that step seen from the object may be missed.
struct RayCheckConfig {
  int directions = 144;
  int max_start_cells = 64;
  double max_range_px = 0.0;
};

[[nodiscard]] bool visible_from_robot_cells(const cv::Mat& free, const cv::Mat& fits, const CellBox& box,
                                            const RayCheckConfig& config = {});

}  // namespace floorcue
