#pragma once

#include <opencv2/core.hpp>

#include "core/map/occupancy_grid.hpp"

namespace floorcue {

// From drawn walls to a floor plan (docs/cad-import.md, "Walls, inside and outside"). Masks are
// CV_8U, grid-sized, 255 = set.

// Cells outside the building: 4-connected to the grid's border through cells that are neither
// walls nor barriers (door openings, door leaves and swings close the building for this fill).
[[nodiscard]] cv::Mat outside_cells(const cv::Mat& walls, const cv::Mat& barriers);

// Turns free pockets inside the building that are narrower than `max_width_m` into walls: the
// space between the two lines of a wall drawn as outlines, the inside of a closed wall outline or
// column. A pocket's width is that of the widest disc that fits in it. Returns the cells filled.
int fill_cavities(cv::Mat& walls, const cv::Mat& outside, double max_width_m, double resolution_m_per_px);

// The floor plan: walls 100, outside -1 (unknown), everything else 0 (free).
[[nodiscard]] OccupancyGrid floor_plan_grid(const OccupancyGrid& frame, const cv::Mat& walls,
                                            const cv::Mat& outside);

}  // namespace floorcue
