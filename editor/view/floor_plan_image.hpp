#pragma once

#include <QImage>

#include "core/map/occupancy_grid.hpp"

namespace floorcue::editor {

// The floor plan as the localizer sees it: one grey pixel per cell, free white, occupied
// black, unknown map_saver's grey (205), intermediate values of scale maps in between.
[[nodiscard]] QImage floor_plan_image(const OccupancyGrid& grid);

}  // namespace floorcue::editor
