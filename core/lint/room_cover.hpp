#pragma once

#include <map>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "core/map/occupancy_grid.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue {

// A run of cells [col_begin, col_end) in one grid row.
struct CellSpan {
  int row = 0;
  int col_begin = 0;
  int col_end = 0;
};

// Which cells each room of a level covers, with the region_raster.hpp convention: a cell
// belongs to a polygon when its centre lies inside it (even-odd rule). Unlike a label image,
// overlaps are kept: every room has its own spans, and overlapping cells are counted per
// pair of rooms.
struct RoomCover {
  std::vector<std::vector<CellSpan>> spans;  // per room index of Level::rooms
  cv::Mat first_room;                        // CV_32S: 1 + index of the first room covering a cell, 0 = none
  std::map<std::pair<int, int>, int> overlap_cells;  // (room index a < b) -> cells covered by both

  [[nodiscard]] int room_at(int col, int row) const { return first_room.at<int>(row, col) - 1; }
};

// Cells of `polygon` (metres) on `grid`, clipped to the grid, row by row.
[[nodiscard]] std::vector<CellSpan> polygon_spans(const Polygon& polygon, const OccupancyGrid& grid);

[[nodiscard]] RoomCover cover_rooms(const Level& level);

}  // namespace floorcue
