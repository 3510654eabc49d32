#pragma once

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "core/map/semantic_map.hpp"
#include "core/render/map_render.hpp"
#include "core/visibility/visibility_map.hpp"

namespace floorcue {

struct VisibilityPictureOptions {
  RenderOptions render;      // scale, legend, title... of the map underneath
  std::optional<Point2> at;  // also draw the bearings visible from this point as rays
};

// Heat map of how many of the bins see class `class_index` from each free cell (paper Sec.
// III-D), over the picture of the level (core/render); the class's objects outlined. With `at`,
// a ray from that point for each visible bin, drawn to where the ray stops (first occupied or
// unknown cell, or the range). floorcue::Error when `vis` is not of this level's size or the
// class index is out of range.
[[nodiscard]] cv::Mat render_visibility(const SemanticMap& map, size_t level_index, const VisibilityMap& vis,
                                        int class_index, const VisibilityPictureOptions& options = {});

// The end points of the rays of the bins in `bins` from `from` (world metres): where each ray of
// the model stops, in bin order. Empty when `from` is not in a free cell.
[[nodiscard]] std::vector<Point2> ray_ends(const OccupancyGrid& grid, const VisibilityConfig& config, const Point2& from,
                                           const BinMask& bins);

// Colour of a heat-map cell seen in `count` of `bins` bins (count >= 1): a viridis-like ramp.
[[nodiscard]] Rgb heat_color(int count, int bins);

}  // namespace floorcue
