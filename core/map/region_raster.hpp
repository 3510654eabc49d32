#pragma once

#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "core/map/occupancy_grid.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue {

// Conversions between room regions (polygons in metres) and label images (one int per
// pixel of a level's grid, 0 = no room). Used by roomseg.png import/export and by the
// automatic room segmentation.
//
// Polygon -> raster: a pixel belongs to a polygon when its centre lies inside it (even-odd
// rule, the same test as geometry.hpp's contains()).
// Raster -> polygon: the exact outline of the pixel region along pixel edges ("crack"
// boundary), with collinear vertices removed. Pixels that touch only at a corner are not
// connected (4-connectivity); where the outline passes such a corner twice the polygon
// touches itself at that one point, which the centre test handles correctly. The two are
// exact inverses for a region that is one 4-connected piece without holes, so roomseg
// import -> export -> import is lossless for such regions.

struct LabelPolygon {
  int label = 0;
  Polygon polygon;         // outer boundary of the largest 4-connected piece, counter-clockwise
                           // in world metres (positive signed_area), starting at its top-left
                           // vertex
  int pixel_count = 0;     // pixels with this label
  int piece_count = 0;     // 4-connected pieces with this label (1 = a single region)
  int hole_count = 0;      // holes in the largest piece (8-connected areas of other pixels it
                           // encloses; `polygon` covers them)
  int hole_pixels = 0;     // pixels inside `polygon` that do not carry the label (the holes)
  int dropped_pixels = 0;  // pixels of the label outside the largest piece (smaller pieces)
};

// One entry per label value > 0 present in `labels` (CV_32S, grid-sized), sorted by label;
// values <= 0 are "no room". Largest piece: most pixels, ties to the first in row-major
// order. `simplify_tolerance_m` > 0 additionally simplifies outlines (Douglas-Peucker on the
// closed outline, in metres; the result keeps at least 3 vertices but may self-intersect
// when the tolerance is large against the room); 0 keeps them exact.
// Throws floorcue::Error when `labels` is not CV_32S or not the grid's size.
[[nodiscard]] std::vector<LabelPolygon> polygons_from_labels(const cv::Mat& labels, const OccupancyGrid& grid,
                                                             double simplify_tolerance_m = 0.0);

// Paints each polygon with its value (CV_32S, grid-sized, 0 elsewhere). Later entries win
// where polygons overlap. Polygons with fewer than 3 vertices paint nothing.
[[nodiscard]] cv::Mat rasterize_polygons(const std::vector<std::pair<int, Polygon>>& polygons,
                                         const OccupancyGrid& grid);

// What a pixel of rasterize_rooms() holds.
enum class RoomLabelValue {
  kIndexPlusOne,  // index in level.rooms + 1: roomseg.png's convention (MAPhisto)
  kRoomId,        // Room::id (ids must be > 0 to be told apart from "no room")
};

// Label image of a level's rooms over level.floor_plan.grid (which must be loaded; an empty
// grid gives an empty Mat). Rooms without a region paint nothing; later rooms win where
// regions overlap. Note: kIndexPlusOne depends on the order of level.rooms (the native
// format keeps them sorted by id).
[[nodiscard]] cv::Mat rasterize_rooms(const Level& level,
                                      RoomLabelValue value = RoomLabelValue::kIndexPlusOne);

}  // namespace floorcue
