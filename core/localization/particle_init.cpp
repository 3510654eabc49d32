#include "core/localization/particle_init.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace floorcue {

CellSampler::CellSampler(const OccupancyGrid& grid, std::vector<uint32_t> cells)
    : cells_(std::move(cells)),
      width_(grid.width_px()),
      height_(grid.height_px()),
      resolution_m_(grid.resolution_m_per_px()),
      origin_m_(grid.origin_m()) {}

CellSampler CellSampler::free_cells(const OccupancyGrid& grid) {
  std::vector<uint32_t> cells;
  for (int row = 0; row < grid.height_px(); ++row) {
    for (int col = 0; col < grid.width_px(); ++col) {
      if (grid.state(col, row) == CellState::kFree) cells.push_back(static_cast<uint32_t>(grid.index(col, row)));
    }
  }
  return {grid, std::move(cells)};
}

CellSampler CellSampler::free_cells_in_category(const OccupancyGrid& grid, const Level& level,
                                                const std::string& category) {
  std::vector<uint32_t> cells;
  for (const Room& room : level.rooms) {
    if (room.category != category || room.region.size() < 3) continue;
    // Only the cells under the room's bounding box are tested.
    const Rect box = bounding_box(room.region);
    const Eigen::Vector2i a = grid.world_to_cell({box.x_min_m, box.y_max_m});
    const Eigen::Vector2i b = grid.world_to_cell({box.x_max_m, box.y_min_m});
    for (int row = std::max(0, a.y()); row <= std::min(grid.height_px() - 1, b.y()); ++row) {
      for (int col = std::max(0, a.x()); col <= std::min(grid.width_px() - 1, b.x()); ++col) {
        if (grid.state(col, row) == CellState::kFree && contains(room.region, grid.cell_center(col, row))) {
          cells.push_back(static_cast<uint32_t>(grid.index(col, row)));
        }
      }
    }
  }
  // Rooms may overlap: each cell once.
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return {grid, std::move(cells)};
}

Pose2 CellSampler::sample(Rng& rng) const {
  const uint32_t flat = cells_[rng.below(cells_.size())];
  const auto col = static_cast<int>(flat % static_cast<uint32_t>(width_));
  const auto row = static_cast<int>(flat / static_cast<uint32_t>(width_));
  // Lower-left corner of the cell (map_server convention), then a uniform offset inside it.
  const double x0 = origin_m_.x() + col * resolution_m_;
  const double y0 = origin_m_.y() + (height_ - 1 - row) * resolution_m_;
  const double x = x0 + rng.uniform() * resolution_m_;
  const double y = y0 + rng.uniform() * resolution_m_;
  const double yaw = std::numbers::pi - rng.uniform() * 2.0 * std::numbers::pi;  // (-pi, pi]
  return {x, y, yaw};
}

void init_from_sampler(ParticleSet& particles, size_t n, const CellSampler& sampler, Rng& rng) {
  init_from_mixture(particles, n, sampler, sampler, 0, rng);
}

void init_from_mixture(ParticleSet& particles, size_t n, const CellSampler& sampler, const CellSampler& other,
                       size_t from_other, Rng& rng) {
  particles.resize(n);
  const size_t first = n - std::min(n, from_other);
  for (size_t i = 0; i < n; ++i) particles.set_pose(i, (i < first ? sampler : other).sample(rng));
  particles.set_uniform_weights();
}

void init_gaussian(ParticleSet& particles, size_t n, const Pose2& mean, const Pose2& stddev, Rng& rng) {
  particles.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const double x = rng.normal(mean.x_m, stddev.x_m);
    const double y = rng.normal(mean.y_m, stddev.y_m);
    const double yaw = wrap_angle(rng.normal(mean.yaw_rad, stddev.yaw_rad));
    particles.set_pose(i, {x, y, yaw});
  }
  particles.set_uniform_weights();
}

}  // namespace floorcue
