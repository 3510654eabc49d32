#pragma once

#include <string>
#include <vector>

#include "core/localization/particle_set.hpp"
#include "core/localization/random.hpp"
#include "core/map/occupancy_grid.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue {

// Draws poses uniformly over a set of grid cells: a cell uniformly, a position uniformly
// inside it, a yaw uniformly in (-pi, pi]. Sampling never loops: the cells are listed once.
class CellSampler {
 public:
  CellSampler() = default;
  CellSampler(const OccupancyGrid& grid, std::vector<uint32_t> cells);

  // Every free cell of the grid (global localization).
  [[nodiscard]] static CellSampler free_cells(const OccupancyGrid& grid);
  // The free cells whose centre lies in a room of `category` (paper Sec. III-F); empty when
  // no such room has free cells.
  [[nodiscard]] static CellSampler free_cells_in_category(const OccupancyGrid& grid, const Level& level,
                                                          const std::string& category);

  [[nodiscard]] bool empty() const { return cells_.empty(); }
  [[nodiscard]] size_t size() const { return cells_.size(); }
  [[nodiscard]] Pose2 sample(Rng& rng) const;

 private:
  std::vector<uint32_t> cells_;  // flat index row * width + col
  int width_ = 0;
  int height_ = 0;
  double resolution_m_ = 0.0;
  Point2 origin_m_ = Point2::Zero();
};

// n particles from `sampler`, uniform weights.
void init_from_sampler(ParticleSet& particles, size_t n, const CellSampler& sampler, Rng& rng);
// n particles, `from_other` of them from `other` and the rest from `sampler`, uniform weights.
void init_from_mixture(ParticleSet& particles, size_t n, const CellSampler& sampler, const CellSampler& other,
                       size_t from_other, Rng& rng);
// n particles around `mean` with independent Gaussian noise of `stddev` (x, y, yaw),
// uniform weights (tracking).
void init_gaussian(ParticleSet& particles, size_t n, const Pose2& mean, const Pose2& stddev, Rng& rng);

}  // namespace floorcue
