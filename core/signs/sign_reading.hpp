#pragma once

#include <vector>

#include "core/map/occupancy_grid.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue {

// Where a sign can be read from (issue 28), as the visibility maps say where an object can be
// seen from (Sec. III-D): within a reading distance, within an angle of the sign's facing, and
// with nothing occupied on the line of sight. The paper's code keeps one bounding box of such
// cells per room name (hsmcl's TextMaps/<room>.png, blue channel); floorcue keeps the cells.
struct SignReadingConfig {
  // A door sign's 3-5 cm letters are a few pixels high at this distance to the paper's
  // 640 x 480 cameras (fx 615 px): 4 cm at 4 m is 6 px, about what text recognition needs.
  double max_range_m = 4.0;
  // Closer than this a 0.3 m wide sign does not fit the image (fx 615 px, 640 px wide: 0.29 m),
  // and the robot's footprint keeps its cameras away from walls anyway.
  double min_range_m = 0.5;
  // Text seen more obliquely than this from the sign's normal is too foreshortened to read.
  double max_angle_rad = 1.0471975511965976;  // 60 degrees
};

// The point just in front of the sign, half a cell off its wall, where lines of sight end.
[[nodiscard]] Point2 sign_front(const Sign& sign, double resolution_m);

// Whether a reader at `from` can read `sign` on `sight` (walls and closed doors occlude):
// within [min_range, max_range] and the angle, and every cell on the segment from `from` to sign_front() is not
// occupied.
[[nodiscard]] bool can_read(const OccupancyGrid& sight, const Sign& sign, const Point2& from,
                            const SignReadingConfig& config);

// The free cells of `grid` (row-major indices) from which `sign` can be read, ascending.
[[nodiscard]] std::vector<size_t> readable_cells(const OccupancyGrid& grid, const Sign& sign,
                                                 const SignReadingConfig& config);

}  // namespace floorcue
