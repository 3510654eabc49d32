#include "core/visibility/visibility_picture.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>

#include "core/common/error.hpp"
#include "core/render/palette.hpp"
#include "core/visibility/ray_march.hpp"

namespace floorcue {

Rgb heat_color(int count, int bins) {
  // Five stops of matplotlib's viridis, linearly interpolated.
  static constexpr Rgb kStops[] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  const double t = bins <= 1 ? 1.0 : std::clamp((count - 1.0) / (bins - 1.0), 0.0, 1.0);
  const double x = t * 4;
  const int i = std::min(3, static_cast<int>(x));
  const double f = x - i;
  auto lerp = [f](uint8_t a, uint8_t b) { return static_cast<uint8_t>(std::lround(a + (b - a) * f)); };
  return {lerp(kStops[i].r, kStops[i + 1].r), lerp(kStops[i].g, kStops[i + 1].g), lerp(kStops[i].b, kStops[i + 1].b)};
}

std::vector<Point2> ray_ends(const OccupancyGrid& grid, const VisibilityConfig& config, const Point2& from,
                             const BinMask& bins) {
  const Eigen::Vector2i cell = grid.world_to_cell(from);
  if (!grid.is_free(cell.x(), cell.y())) return {};
  const VisibilityRaster raster = VisibilityRaster::build(grid, {});
  const std::vector<RayDirection> dirs = ray_directions(config.bins);
  const double range_cells = config.max_range_m / grid.resolution_m_per_px();
  std::vector<Point2> ends;
  for (int k = 0; k < config.bins; ++k) {
    if (!bins.test(k)) continue;
    const double angle = 2 * std::numbers::pi * k / config.bins;
    const Eigen::Vector2d dir(std::cos(angle), std::sin(angle));
    int last_col = cell.x();
    int last_row = cell.y();
    march_ray(
        dirs[static_cast<size_t>(k)], range_cells, cell.x(), cell.y(),
        [&](int c, int r) {
          if (!raster.contains(c, r)) return RayStep::kStop;
          last_col = c;
          last_row = r;
          return raster.blocked(c, r) ? RayStep::kStop : RayStep::kContinue;
        },
        [&](int c, int r) -> int64_t { return raster.skip[raster.index(c, r)] - 1; });
    // Length along the ray to the far side of the last cell it visited, at most the range.
    const Point2 centre = grid.cell_center(cell.x(), cell.y());
    double t_m = (grid.cell_center(last_col, last_row) - centre).dot(dir) + grid.resolution_m_per_px() / 2;
    if (config.max_range_m > 0) t_m = std::min(t_m, config.max_range_m);
    ends.push_back(from + std::max(0.0, t_m) * dir);
  }
  return ends;
}

namespace {

LegendSection heat_legend(const std::string& class_name, int bins) {
  LegendSection s{"Bins seeing " + class_name, {}};
  for (int count : {1, std::max(1, bins / 4), std::max(1, bins / 2), std::max(1, 3 * bins / 4), bins}) {
    if (!s.entries.empty() && s.entries.back().label == std::to_string(count) + " of " + std::to_string(bins)) continue;
    s.entries.push_back({std::to_string(count) + " of " + std::to_string(bins), with_alpha(heat_color(count, bins)),
                         {}, SwatchKind::kFill});
  }
  return s;
}

cv::Mat heat_cells(const VisibilityMap& vis, int class_index) {
  cv::Mat cells(vis.height_px(), vis.width_px(), CV_8UC4, cv::Scalar(0, 0, 0, 0));
  for (int row = 0; row < vis.height_px(); ++row) {
    for (int col = 0; col < vis.width_px(); ++col) {
      const int count = vis.visible_bins(col, row, class_index).count();
      if (count == 0) continue;
      const Rgb c = heat_color(count, vis.bins());
      cells.at<cv::Vec4b>(row, col) = {c.r, c.g, c.b, 230};
    }
  }
  return cells;
}

std::string title_of(const SemanticMap& map, const Level& level, const std::string& class_name,
                     const VisibilityPictureOptions& o) {
  std::ostringstream t;
  t << "Visibility of " << class_name << " - " << default_title(map, level);
  if (o.at) t << " - rays from (" << std::fixed << std::setprecision(2) << o.at->x() << ", " << o.at->y() << ")";
  return t.str();
}

}  // namespace

cv::Mat render_visibility(const SemanticMap& map, size_t level_index, const VisibilityMap& vis, int class_index,
                          const VisibilityPictureOptions& options) {
  const Level& level = visibility_level(map, level_index);
  const OccupancyGrid& grid = level.floor_plan.grid;
  if (grid.width_px() != vis.width_px() || grid.height_px() != vis.height_px()) {
    throw Error("the visibility map is " + std::to_string(vis.width_px()) + " x " + std::to_string(vis.height_px()) +
                " cells, level '" + level.id + "' is " + std::to_string(grid.width_px()) + " x " +
                std::to_string(grid.height_px()));
  }
  if (class_index < 0 || class_index >= static_cast<int>(map.classes.size())) {
    throw Error("class index " + std::to_string(class_index) + " is out of range");
  }
  const ObjectClass& cls = map.classes[static_cast<size_t>(class_index)];
  RenderOptions o = options.render;
  o.object_fill_opacity = std::min(o.object_fill_opacity, 0.2);
  Legend legend = map_legend(map, level, o);
  if (o.legend) legend.sections.push_back(heat_legend(cls.name, vis.bins()));
  Canvas canvas = make_map_canvas(level, o, legend);
  draw_map_content(canvas, map, level, o);
  canvas.overlay_cells(heat_cells(vis, class_index));
  canvas.draw_floor_plan(grid, {.paint_free = false});  // walls back on top of the heat
  const int bold = std::max(2, o.scale);
  for (const Object& obj : level.objects) {
    if (obj.class_name == cls.name) canvas.outline_rect(obj.rect, with_alpha(cls.color), bold);
  }
  if (options.at) {
    const Eigen::Vector2i cell = vis.world_to_cell(*options.at);
    const BinMask bins = vis.visible_bins(cell.x(), cell.y(), class_index);
    const VisibilityConfig config{vis.bins(), vis.max_range_m()};
    for (const Point2& end : ray_ends(grid, config, *options.at, bins)) {
      canvas.line(*options.at, end, {200, 0, 0, 255}, std::max(1, o.scale / 2));
    }
    canvas.circle(*options.at, 3.0 * o.scale, {0, 0, 0, 255});
    canvas.circle(*options.at, 2.0 * o.scale, {255, 255, 255, 255});
  }
  std::string title = o.title_text.empty() ? title_of(map, level, cls.name, options) : o.title_text;
  draw_map_annotations(canvas, title, legend, o);
  return canvas.image();
}

}  // namespace floorcue
