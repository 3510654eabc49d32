#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "core/common/diagnostic.hpp"
#include "core/map/occupancy_grid.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue {

// Automatic room regions from a floor plan (docs/room-segmentation.md):
//  1. free space = the grid's free cells (occupied and unknown cells are walls, and so is
//     everything outside the grid);
//  2. clearance = Euclidean distance of every free cell to the nearest wall cell, where
//     islands (8-connected wall pieces that touch neither the grid border nor extend further
//     than a door width: pillars, columns, furniture) do not count as walls;
//  3. seeds = the peaks of clearance that a neck separates from higher ground, on the
//     component tree of the clearance: a neck separates two parts when it is an opening of up
//     to `door_width_m` and both parts are wider than it, or when both parts are at least
//     `widening_m` wider than it (a wide passage between large rooms); the highest peak of
//     every free area is a seed;
//  4. the seeds grow back over all free space in order of decreasing clearance (a watershed
//     on the clearance), so two rooms meet at the narrowest place between them, the door;
//  5. regions smaller than `min_room_area_m2` are removed and step 4 is repeated without
//     them, so their cells join a neighbour (or stay unlabelled when they have none);
//  6. each region becomes a polygon (region_raster.hpp, optionally simplified).
struct RoomSegmentationConfig {
  // Openings (doors, passages) up to this width separate rooms, metres (wider ones: see
  // widening_m). Areas narrower than this everywhere (e.g. a corridor) only keep a room of
  // their own when they touch no other room, unless widening_m separates them. Default 1.7 m: on the
  // hand-segmented JMap (door openings up to 1.55 m, corridors about 2.5 m) every width from 1.55 to 2.2 m
  // gives the same 19 rooms; 1.7 m sits inside that range with a margin to real doors drawn wider
  // (docs/room-segmentation.md).
  double door_width_m = 1.7;
  // Regions with fewer free cells than this area are merged into a neighbour, square metres.
  double min_room_area_m2 = 1.0;
  // Douglas-Peucker tolerance of the room outlines, metres; 0 keeps the exact pixel outline.
  // Default 0.1 m (2 px at 0.05 m/px): removes the staircase where two rooms meet in a door.
  double simplify_tolerance_m = 0.1;
  // An opening of any width separates two areas that are both at least this much wider than
  // it (the diameters of their widest inscribed circles), metres; 0 = only door_width_m
  // separates. Default 1.7 m: the benchmark office plans join rooms of 7 m and more through
  // 2.5 and 3.5 m openings (3.4 and 4.4 m narrower than the rooms), while the bumps of
  // corridors, their crossings and the ends of wall strokes are less than 0.6 m wider than the
  // corridor around them (docs/room-segmentation.md).
  double widening_m = 1.7;
};

struct RoomSegmentation {
  // Rooms with ids 1..N in the order of their first cell (row-major from the top-left), empty
  // names, category "", region = outline of the room's cells (interior obstacles included),
  // simplified by simplify_tolerance_m.
  std::vector<Room> rooms;
  // CV_32S, grid-sized: room id of every free cell that belongs to a room, 0 elsewhere
  // (walls, unknown cells, free areas too small to be a room).
  cv::Mat labels;
  // What the user should know about the result (rule "SEGMENT"): a plan that is mostly
  // unknown (how much, and that only its free space was segmented), a plan without free
  // space, and a result of no rooms or of a single room.
  Diagnostics warnings;
};

// Throws floorcue::Error for a non-positive door width or a negative area, tolerance or widening.
[[nodiscard]] RoomSegmentation segment_rooms(const OccupancyGrid& grid,
                                             const RoomSegmentationConfig& config = {});

// Replaces the rooms of every level of `map` with automatic ones from its floor plan grid
// (which must be loaded): ids 1..N over all levels in level order, names and categories
// empty. Objects are untouched. Returns the number of rooms per level; the segmentation's
// warnings, with the level index set, are appended to `warnings` when given. Throws
// floorcue::Error naming the level when its grid is empty, or for a bad config (then nothing
// is changed).
std::vector<size_t> resegment_rooms(SemanticMap& map, const RoomSegmentationConfig& config = {},
                                    Diagnostics* warnings = nullptr);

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
