#include "core/signs/sign_snap.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace floorcue {

namespace {

struct CellFace {
  Eigen::Vector2i out;  // column/row step from the occupied cell to the free one across the face
  Point2 foot{0, 0};    // the click's nearest point on the face
  double distance_m = 0.0;
};

// The face of occupied cell `wall` on the side `out` (a unit column/row step), as a segment in
// world coordinates, and the click's nearest point on it.
CellFace face_of(const OccupancyGrid& grid, const Eigen::Vector2i& wall, const Eigen::Vector2i& out,
                 const Point2& click) {
  const double half = 0.5 * grid.resolution_m_per_px();
  const Point2 c = grid.cell_center(wall.x(), wall.y());
  // Rows grow downwards, y upwards.
  const Point2 normal(out.x(), -out.y());
  const Point2 along(-normal.y(), normal.x());
  const Point2 middle = c + half * normal;
  const double t = std::clamp((click - middle).dot(along), -half, half);
  const Point2 foot = middle + t * along;
  return {out, foot, (click - foot).norm()};
}

}  // namespace

std::optional<SignPose> snap_sign_to_wall(const OccupancyGrid& grid, const Point2& click, double reach_m) {
  const double res = grid.resolution_m_per_px();
  const Eigen::Vector2i at = grid.world_to_cell(click);
  const int r = static_cast<int>(std::ceil(reach_m / res)) + 1;
  constexpr std::array<std::array<int, 2>, 4> kSteps{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}}};
  std::optional<CellFace> best;
  // Every face between an occupied cell and a free one near the click: the nearest is where a
  // walk from the click meets the wall (or, from inside a wall, leaves it).
  for (int row = at.y() - r; row <= at.y() + r; ++row) {
    for (int col = at.x() - r; col <= at.x() + r; ++col) {
      if (!grid.contains(col, row) || grid.state(col, row) != CellState::kOccupied) continue;
      for (const std::array<int, 2>& step : kSteps) {
        if (!grid.is_free(col + step[0], row + step[1])) continue;
        const CellFace face = face_of(grid, {col, row}, {step[0], step[1]}, click);
        if (face.distance_m <= reach_m && (!best || face.distance_m < best->distance_m)) best = face;
      }
    }
  }
  if (!best) return std::nullopt;
  return SignPose{best->foot,
                  std::atan2(static_cast<double>(-best->out.y()), static_cast<double>(best->out.x()))};
}

}  // namespace floorcue
