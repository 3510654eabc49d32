#pragma once

#include <map>
#include <vector>

#include <opencv2/core.hpp>

#include "core/map/occupancy_grid.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue {

// Conversions between room regions (polygons in metres) and label images (one int per
// pixel of a level's grid, 0 = no room). Used by roomseg.png import/export and by the
// automatic room segmentation.
//
// Polygon -> raster: a pixel belongs to a polygon when its centre lies inside it.
// Raster -> polygon: the exact outline of the pixel region along pixel edges ("crack"
// boundary), with collinear vertices removed. The two are exact inverses for a region
// that is one 4-connected piece without holes, so roomseg import -> export -> import is
// lossless for such regions.

struct LabelPolygon {
  int label = 0;
  Polygon polygon;        // outer boundary of the largest 4-connected piece, counter-clockwise
  int pixel_count = 0;    // pixels with this label
  int piece_count = 0;    // 4-connected pieces with this label (1 = a single region)
  int hole_count = 0;     // holes in the largest piece (not represented in `polygon`)
  int dropped_pixels = 0; // pixels of the label outside `polygon` (smaller pieces, holes)
};

// One entry per label value > 0 present in `labels` (CV_32S, grid-sized), sorted by label.
// `simplify_tolerance_m` > 0 additionally simplifies outlines (Douglas-Peucker, in metres);
// 0 keeps them exact.
[[nodiscard]] std::vector<LabelPolygon> polygons_from_labels(const cv::Mat& labels,
                                                             const OccupancyGrid& grid,
                                                             double simplify_tolerance_m = 0.0);

// Paints each polygon with its value (CV_32S, grid-sized, 0 elsewhere). Later entries win
// where polygons overlap.
[[nodiscard]] cv::Mat rasterize_polygons(const std::vector<std::pair<int, Polygon>>& polygons,
                                         const OccupancyGrid& grid);

// Label image of a level's rooms: value = room id + offset (roomseg.png uses index + 1).
[[nodiscard]] cv::Mat rasterize_rooms(const Level& level);

}  // namespace floorcue
