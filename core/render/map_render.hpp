#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "core/map/semantic_map.hpp"
#include "core/render/annotations.hpp"
#include "core/render/canvas.hpp"

namespace floorcue {

inline constexpr int kMaxRenderScale = 16;

// What render_map draws. Sizes of text, legend and margins grow with `scale` (a factor of
// max(1, scale / 2)), so a picture reads the same at any scale.
struct RenderOptions {
  int scale = 2;            // image pixels per floor-plan cell, 1..kMaxRenderScale
  bool legend = true;       // room categories and the object classes on the level
  bool scale_bar = true;    // a round length in metres under the map, up to a third of its width
  bool room_labels = true;  // name and "#id" at each room
  bool title = true;
  std::string title_text;             // "" = default_title(map, level)
  double room_tint_opacity = 0.3;     // over free space only: walls stay black
  double object_fill_opacity = 0.35;  // objects also get an opaque outline in their class colour
};

// Level `level_id` of `map`, or the first level for "". floorcue::Error lists the ids there are.
[[nodiscard]] const Level& find_level(const SemanticMap& map, const std::string& level_id);

// "<map name> - level <id> (<level name>)", the map's file stem standing in for a missing name.
[[nodiscard]] std::string default_title(const SemanticMap& map, const Level& level);

// Legend of a level: "Rooms" (categories used, with counts, in the map's order; unlisted ones
// and "(no category)" after) and "Objects" (classes present, with counts, dynamic ones marked).
[[nodiscard]] Legend map_legend(const SemanticMap& map, const Level& level,
                                const RenderOptions& options = {});

// The pieces of render_map, for pictures that draw more over a map (trajectories, heat maps):
//   Legend legend = map_legend(map, level, o);  legend.sections.push_back(...);
//   Canvas canvas = make_map_canvas(level, o, legend, title);
//   draw_map_content(canvas, map, level, o);  ...own drawing...
//   draw_map_annotations(canvas, title, legend, o);
// make_map_canvas leaves room for the title above, the legend right and the scale bar below;
// the canvas is made wide enough for `title` too ("" = no width reserved for it: a long title
// on a narrow map may then be cut off at the right).
[[nodiscard]] Canvas make_map_canvas(const Level& level, const RenderOptions& options, const Legend& legend,
                                     const std::string& title = "");
// Outlines of LiDAR obstacle objects (ObjectClass::lidar_obstacle) are this many times as
// thick as other objects' outlines; the legend marks their classes "LiDAR obstacle".
inline constexpr int kObstacleOutline = 3;
// Signs are drawn in one dark blue, their plaque thick and their facing an arrow.
inline constexpr Rgb kSignColor{0x1f, 0x3a, 0x93};

// Floor plan, room tints, objects and room labels, rooms and objects in id order.
void draw_map_content(Canvas& canvas, const SemanticMap& map, const Level& level,
                      const RenderOptions& options);
// Frame around the map, title, legend and scale bar, in the margins make_map_canvas left.
void draw_map_annotations(Canvas& canvas, const std::string& title, const Legend& legend,
                          const RenderOptions& options);

// The whole picture of one level (BGR). Deterministic: the same map and options give the same
// pixels. floorcue::Error when the level has no floor plan loaded or the options are out of range.
[[nodiscard]] cv::Mat render_map(const SemanticMap& map, const Level& level,
                                 const RenderOptions& options = {});

// A point inside the polygon to put its label at: the area centroid when it is inside,
// otherwise the middle of the widest horizontal span through it.
[[nodiscard]] Point2 label_point(const Polygon& polygon);

}  // namespace floorcue
