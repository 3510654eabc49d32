#pragma once

#include <vector>

#include <QColor>
#include <QImage>
#include <QLineF>

#include "core/map/semantic_map.hpp"
#include "core/visibility/object_visibility.hpp"
#include "core/visibility/visibility_map.hpp"

namespace floorcue::editor {

// One pixel per cell: how many bins see class `class_index` from the cell, coloured as
// `floorcue visibility show` colours it (core's heat_color), half transparent; cells that see
// nothing of it are transparent.
[[nodiscard]] QImage visibility_heat_image(const VisibilityMap& vis, int class_index);

// One pixel per cell of `grid`: the cells a sign can be read from (core's readable_cells),
// in `color`, half transparent; the others transparent.
[[nodiscard]] QImage readable_cells_image(const OccupancyGrid& grid, const std::vector<size_t>& cells,
                                          const QColor& color);

// A ray of the visibility model, in scene coordinates, coloured by class.
struct SceneRay {
  QLineF line;
  QColor color;
};

// "See from here": for each class with a visible object, the rays of the bins in which it is
// seen from `from`, drawn to where the model's ray stops (core's ray_ends).
[[nodiscard]] std::vector<SceneRay> visible_rays(const SemanticMap& map, const OccupancyGrid& grid,
                                                 const VisibilityConfig& config, const Point2& from,
                                                 const std::vector<VisibleObject>& visible);

}  // namespace floorcue::editor
