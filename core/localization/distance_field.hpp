#pragma once

#include <vector>

#include "core/map/occupancy_grid.hpp"

namespace floorcue {

// Which cells the LiDAR model measures distances to (paper Sec. III-C).
enum class EdtObstacles {
  // Only the boundary of occupied regions (an occupied cell with a 4-neighbour that is not
  // occupied), as the reference implementation does: a beam end deep inside a thick wall
  // is then far from an obstacle, since a real beam stops at the wall's surface.
  kBoundary,
  kOccupied,  // every occupied cell
};

// The Euclidean distance transform of a floor plan (Felzenszwalb & Huttenlocher, exact, in
// O(cells)): for every cell, the metric distance from its centre to the centre of the
// nearest obstacle cell. Rows are the grid's (row 0 = top image row).
class DistanceField {
 public:
  DistanceField() = default;
  [[nodiscard]] static DistanceField build(const OccupancyGrid& grid, EdtObstacles obstacles = EdtObstacles::kBoundary);

  [[nodiscard]] int width_px() const { return width_; }
  [[nodiscard]] int height_px() const { return height_; }
  // Metres; +infinity when the grid has no obstacle at all.
  [[nodiscard]] float distance_m(int col, int row) const {
    return distance_m_[static_cast<size_t>(row) * static_cast<size_t>(width_) + static_cast<size_t>(col)];
  }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<float> distance_m_;
};

// The 1D squared distance transform of `f` (0 at obstacles, a large value elsewhere): the
// lower envelope of parabolas. Exposed for the tests.
void squared_distance_transform_1d(const std::vector<double>& f, std::vector<double>& d);

}  // namespace floorcue
