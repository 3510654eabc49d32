#include "core/lint/room_cover.hpp"

#include <algorithm>
#include <cmath>

namespace floorcue {

std::vector<CellSpan> polygon_spans(const Polygon& polygon, const OccupancyGrid& grid) {
  std::vector<CellSpan> out;
  if (polygon.size() < 3 || grid.empty()) return out;
  // Vertices in continuous pixel coordinates: pixel (u, v) spans [u, u+1) x [v, v+1).
  std::vector<Eigen::Vector2d> px;
  px.reserve(polygon.size());
  double v_min = 1e300;
  double v_max = -1e300;
  for (const Point2& p : polygon) {
    px.push_back(grid.world_to_pixel(p));
    v_min = std::min(v_min, px.back().y());
    v_max = std::max(v_max, px.back().y());
  }
  const int row_begin = std::max(0, static_cast<int>(std::floor(v_min - 0.5)));
  const int row_end = std::min(grid.height_px(), static_cast<int>(std::ceil(v_max + 0.5)));
  std::vector<double> xs;
  for (int row = row_begin; row < row_end; ++row) {
    const double y = row + 0.5;  // the row's cell centres
    xs.clear();
    for (size_t i = 0, n = px.size(), j = n - 1; i < n; j = i++) {
      const Eigen::Vector2d& a = px[i];
      const Eigen::Vector2d& b = px[j];
      if ((a.y() > y) != (b.y() > y)) xs.push_back(a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
    }
    std::sort(xs.begin(), xs.end());
    for (size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Cells whose centre u + 0.5 lies in [xs[k], xs[k+1]).
      const int c0 = std::max(0, static_cast<int>(std::ceil(xs[k] - 0.5)));
      const int c1 = std::min(grid.width_px(), static_cast<int>(std::ceil(xs[k + 1] - 0.5)));
      if (c1 > c0) out.push_back({row, c0, c1});
    }
  }
  return out;
}

RoomCover cover_rooms(const Level& level) {
  const OccupancyGrid& grid = level.floor_plan.grid;
  RoomCover cover;
  cover.first_room = cv::Mat::zeros(std::max(grid.height_px(), 1), std::max(grid.width_px(), 1), CV_32S);
  cover.spans.resize(level.rooms.size());
  for (size_t r = 0; r < level.rooms.size(); ++r) {
    cover.spans[r] = polygon_spans(level.rooms[r].region, grid);
    const int label = static_cast<int>(r) + 1;
    for (const CellSpan& s : cover.spans[r]) {
      int* row = cover.first_room.ptr<int>(s.row);
      for (int c = s.col_begin; c < s.col_end; ++c) {
        if (row[c] == 0) {
          row[c] = label;
        } else {
          ++cover.overlap_cells[{row[c] - 1, static_cast<int>(r)}];
        }
      }
    }
  }
  return cover;
}

}  // namespace floorcue
