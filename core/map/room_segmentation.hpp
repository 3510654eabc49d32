#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "core/map/occupancy_grid.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue {

// Automatic room regions from a floor plan (docs/room-segmentation.md):
//  1. free space = the grid's free cells (occupied and unknown cells are walls, and so is
//     everything outside the grid);
//  2. clearance = Euclidean distance of every free cell to the nearest wall cell, where
//     islands (8-connected wall pieces that touch neither the grid border nor more than a
//     door-wide square of cells: pillars, columns, furniture) do not count as walls;
//  3. seeds = 4-connected areas whose clearance exceeds half the door width, so that every
//     opening up to `door_width_m` wide separates two seeds; a free area that holds no such
//     cell (narrower than a door everywhere) becomes one seed of its own;
//  4. the seeds grow back over all free space in order of decreasing clearance (a watershed
//     on the clearance), so two rooms meet at the narrowest place between them, the door;
//  5. regions smaller than `min_room_area_m2` are removed and step 4 is repeated without
//     them, so their cells join a neighbour (or stay unlabelled when they have none);
//  6. each region becomes a polygon (region_raster.hpp, optionally simplified).
struct RoomSegmentationConfig {
  // Openings (doors, passages) up to this width separate rooms, metres. Areas narrower than
  // this everywhere (e.g. a corridor) only keep a room of their own when they touch no other
  // room. Default 1.7 m: on the hand-segmented JMap (door openings up to 1.55 m, corridors
  // about 2.5 m) every width from 1.55 to 2.2 m gives the same 19 rooms; 1.7 m sits inside
  // that range with a margin to real doors drawn wider (docs/room-segmentation.md).
  double door_width_m = 1.7;
  // Regions with fewer free cells than this area are merged into a neighbour, square metres.
  double min_room_area_m2 = 1.0;
  // Douglas-Peucker tolerance of the room outlines, metres; 0 keeps the exact pixel outline.
  // Default 0.1 m (2 px at 0.05 m/px): removes the staircase where two rooms meet in a door.
  double simplify_tolerance_m = 0.1;
};

struct RoomSegmentation {
  // Rooms with ids 1..N in the order of their first cell (row-major from the top-left), empty
  // names, category "", region = outline of the room's cells (interior obstacles included),
  // simplified by simplify_tolerance_m.
  std::vector<Room> rooms;
  // CV_32S, grid-sized: room id of every free cell that belongs to a room, 0 elsewhere
  // (walls, unknown cells, free areas too small to be a room).
  cv::Mat labels;
};

// Throws floorcue::Error for a non-positive door width or a negative area or tolerance.
[[nodiscard]] RoomSegmentation segment_rooms(const OccupancyGrid& grid,
                                             const RoomSegmentationConfig& config = {});

// Replaces the rooms of every level of `map` with automatic ones from its floor plan grid
// (which must be loaded): ids 1..N over all levels in level order, names and categories
// empty. Objects are untouched. Returns the number of rooms per level. Throws floorcue::Error
// naming the level when its grid is empty, or for a bad config (then nothing is changed).
std::vector<size_t> resegment_rooms(SemanticMap& map, const RoomSegmentationConfig& config = {});

// Agreement of one reference region with a segmentation.
struct RegionMatch {
  int reference_label = 0;
  int best_label = 0;  // label of `candidate` with the highest IoU (0 = none overlaps)
  double iou = 0.0;    // |R n C| / |R u C| counted over the cells of `mask`
  int reference_cells = 0;
};

// For every label > 0 of `reference`, the label of `candidate` that overlaps it best, counting
// only cells where `mask` (CV_8U, non-zero = counted; e.g. the free cells) is set. All three
// images have the same size; reference and candidate are CV_32S. Sorted by reference label.
[[nodiscard]] std::vector<RegionMatch> best_match_iou(const cv::Mat& reference, const cv::Mat& candidate,
                                                      const cv::Mat& mask);

// CV_8U mask of the grid's free cells (1 = free).
[[nodiscard]] cv::Mat free_cells(const OccupancyGrid& grid);

}  // namespace floorcue
