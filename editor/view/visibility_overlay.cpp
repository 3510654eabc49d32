#include "editor/view/visibility_overlay.hpp"

#include <map>
#include <string>

#include "core/visibility/visibility_picture.hpp"
#include "editor/view/scene_coords.hpp"

namespace floorcue::editor {

namespace {
constexpr int kOverlayAlpha = 170;
}  // namespace

QImage visibility_heat_image(const VisibilityMap& vis, int class_index) {
  QImage image(vis.width_px(), vis.height_px(), QImage::Format_ARGB32);
  image.fill(Qt::transparent);
  for (int row = 0; row < vis.height_px(); ++row) {
    auto* line = reinterpret_cast<QRgb*>(image.scanLine(row));
    for (int col = 0; col < vis.width_px(); ++col) {
      const int count = vis.visible_bins(col, row, class_index).count();
      if (count == 0) continue;
      const Rgb c = heat_color(count, vis.bins());
      line[col] = qRgba(c.r, c.g, c.b, kOverlayAlpha);
    }
  }
  return image;
}

QImage readable_cells_image(const OccupancyGrid& grid, const std::vector<size_t>& cells,
                            const QColor& color) {
  QImage image(grid.width_px(), grid.height_px(), QImage::Format_ARGB32);
  image.fill(Qt::transparent);
  const QRgb pixel = qRgba(color.red(), color.green(), color.blue(), kOverlayAlpha / 2);
  const auto width = static_cast<size_t>(grid.width_px());
  for (const size_t cell : cells) {
    reinterpret_cast<QRgb*>(image.scanLine(static_cast<int>(cell / width)))[cell % width] = pixel;
  }
  return image;
}

std::vector<SceneRay> visible_rays(const SemanticMap& map, const OccupancyGrid& grid,
                                   const VisibilityConfig& config, const Point2& from,
                                   const std::vector<VisibleObject>& visible) {
  std::map<std::string, BinMask> by_class;
  for (const VisibleObject& o : visible) by_class[o.class_name] |= o.bins;
  std::vector<SceneRay> rays;
  for (const auto& [name, bins] : by_class) {
    const ObjectClass* cls = map.find_class(name);
    const QColor color =
        cls != nullptr ? QColor(cls->color.r, cls->color.g, cls->color.b) : QColor(Qt::black);
    for (const Point2& end : ray_ends(grid, config, from, bins))
      rays.push_back({{to_scene(from), to_scene(end)}, color});
  }
  return rays;
}

}  // namespace floorcue::editor
