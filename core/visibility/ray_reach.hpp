#pragma once

#include <cstdint>
#include <vector>

#include "core/visibility/ray_march.hpp"
#include "core/visibility/visibility_raster.hpp"

namespace floorcue {

// Whether the ray of direction `d` from free cell (col, row) visits a cell of `box` before it
// stops (march_ray's rules; only blocked cells, the grid edge and the range stop it, labels do
// not matter otherwise). A start cell inside the box counts.
[[nodiscard]] bool ray_reaches_box(const VisibilityRaster& raster, const RayDirection& d, double range_cells, int col,
                                   int row, const GridBox& box);

// Appends to `out` the row-major index of every free cell whose ray of direction `d` reaches
// `box` (ray_reaches_box), in increasing order. Only cells in the strip the box sweeps
// backwards along the ray (grown by a cell for rounding) are tried, so the cost is the strip's
// area times the ray lengths up to the box, not the grid's.
void cells_reaching_box(const VisibilityRaster& raster, const RayDirection& d, double range_cells, const GridBox& box,
                        std::vector<uint32_t>& out);

}  // namespace floorcue
