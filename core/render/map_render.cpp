#include "core/render/map_render.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <vector>

#include "core/common/error.hpp"
#include "core/map/lidar_obstacles.hpp"
#include "core/render/palette.hpp"

namespace floorcue {

namespace {

constexpr const char* kNoCategory = "(no category)";

// Text, legend and margins grow with the scale so that a picture reads alike at any scale.
struct Layout {
  double ui = 1.0;
  int pad_px = 10;
  TextStyle title;
  TextStyle room_name;
  TextStyle room_id;
  LegendStyle legend;
  ScaleBarStyle bar;
};

int scaled(double ui, int px) { return static_cast<int>(std::lround(ui * px)); }

Layout layout_for(const RenderOptions& o) {
  Layout l;
  l.ui = std::max(1.0, o.scale / 2.0);
  const int bold = std::max(1, scaled(l.ui, 1));
  l.pad_px = scaled(l.ui, 10);
  l.title = {.font_scale = 0.6 * l.ui, .thickness_px = bold};
  l.room_name = {.font_scale = 0.4 * l.ui,
                 .thickness_px = bold,
                 .halo = true,
                 .h_align = HAlign::kCenter,
                 .v_align = VAlign::kMiddle};
  l.room_id = l.room_name;
  l.room_id.font_scale = 0.33 * l.ui;
  l.room_id.thickness_px = 1;
  l.room_id.color = {90, 90, 90};
  l.legend = {.font_scale = 0.45 * l.ui,
              .swatch_px = scaled(l.ui, 14),
              .row_px = scaled(l.ui, 20),
              .padding_px = scaled(l.ui, 8),
              .gap_px = scaled(l.ui, 6)};
  l.bar = {.bar_height_px = scaled(l.ui, 5),
           .tick_height_px = scaled(l.ui, 5),
           .font_scale = 0.45 * l.ui,
           .label_gap_px = scaled(l.ui, 6)};
  return l;
}

void check_options(const RenderOptions& o) {
  if (o.scale < 1 || o.scale > kMaxRenderScale) {
    throw Error("render scale must be 1.." + std::to_string(kMaxRenderScale) + ", got " +
                std::to_string(o.scale));
  }
}

// The longest round length up to a third of the map's width (at least 40 px).
ScaleBar scale_bar_for(double px_per_m, int map_width_px) {
  return choose_scale_bar(px_per_m, std::max(40, map_width_px / 3));
}

const OccupancyGrid& grid_of(const Level& level) {
  if (level.floor_plan.grid.empty()) {
    throw Error("level " + level.id + " has no floor plan loaded (" + level.floor_plan.image + ")");
  }
  return level.floor_plan.grid;
}

Rgb room_color(const SemanticMap& map, const Room& room) {
  return room.category.empty() ? category_color(-1) : category_color(map.category_index(room.category));
}

LegendSection category_section(const SemanticMap& map, const Level& level, uint8_t alpha) {
  std::map<std::string, int> counts;
  for (const Room& r : level.rooms) ++counts[r.category];
  LegendSection section{"Rooms", {}};
  auto add = [&](const std::string& name, const std::string& shown, const char* note) {
    const Rgb c = name.empty() ? category_color(-1) : category_color(map.category_index(name));
    section.entries.push_back({shown + " (" + std::to_string(counts.at(name)) + note + ")",
                               with_alpha(c, alpha), c, SwatchKind::kFill});
  };
  std::set<std::string> done;
  for (const std::string& c : map.categories) {
    if (counts.contains(c) && !c.empty() && done.insert(c).second) add(c, c, "");
  }
  for (const auto& [name, n] : counts) {
    if (!name.empty() && map.category_index(name) < 0) add(name, name, ", unlisted");
  }
  if (counts.contains("")) add("", kNoCategory, "");
  return section;
}

LegendSection class_section(const SemanticMap& map, const Level& level, uint8_t alpha) {
  std::map<std::string, int> counts;
  for (const Object& o : level.objects) ++counts[o.class_name];
  LegendSection section{"Objects", {}};
  auto add = [&](const std::string& name) {
    const ObjectClass* known = map.find_class(name);
    const Rgb c = class_color(map, name);
    std::string label = name + " (" + std::to_string(counts.at(name));
    if (known == nullptr) label += ", unlisted";
    if (known != nullptr && known->dynamic) label += ", dynamic";
    if (known != nullptr && known->lidar_obstacle) label += ", LiDAR obstacle: thick outline";
    label += ")";
    section.entries.push_back({label, with_alpha(c, alpha), c, SwatchKind::kFillOutline});
  };
  std::set<std::string> done;
  for (const ObjectClass& c : map.classes) {
    if (counts.contains(c.name) && done.insert(c.name).second) add(c.name);
  }
  for (const auto& [name, n] : counts) {
    if (!done.contains(name)) add(name);
  }
  return section;
}

void draw_room_label(Canvas& canvas, const Room& room, const Layout& l) {
  const Eigen::Vector2d at = canvas.to_px(label_point(room.region));
  const std::string id = "#" + std::to_string(room.id);
  if (room.name.empty()) {
    canvas.text_px(at, id, l.room_name);
    return;
  }
  const double name_h = Canvas::text_size(room.name, l.room_name).height;
  const double id_h = Canvas::text_size(id, l.room_id).height;
  const double gap = 3.0 * l.ui;
  const double top = at.y() - (name_h + gap + id_h) / 2.0;
  canvas.text_px({at.x(), top + name_h / 2.0}, room.name, l.room_name);
  canvas.text_px({at.x(), top + name_h + gap + id_h / 2.0}, id, l.room_id);
}

}  // namespace

const Level& find_level(const SemanticMap& map, const std::string& level_id) {
  if (map.levels.empty()) throw Error("the map has no levels", {map.path.string()});
  if (level_id.empty()) return map.levels.front();
  std::string ids;
  for (const Level& l : map.levels) {
    if (l.id == level_id) return l;
    ids += (ids.empty() ? "" : ", ") + l.id;
  }
  throw Error("no level '" + level_id + "' (levels: " + ids + ")", {map.path.string()});
}

std::string default_title(const SemanticMap& map, const Level& level) {
  std::string title = !map.name.empty() ? map.name : map.path.stem().stem().string();
  title += (title.empty() ? "level " : " - level ") + level.id;
  if (!level.name.empty()) title += " (" + level.name + ")";
  return title;
}

Legend map_legend(const SemanticMap& map, const Level& level, const RenderOptions& options) {
  Legend legend;
  if (!options.legend) return legend;
  if (!level.rooms.empty()) {
    legend.sections.push_back(category_section(map, level, alpha_from_opacity(options.room_tint_opacity)));
  }
  if (!level.objects.empty()) {
    legend.sections.push_back(class_section(map, level, alpha_from_opacity(options.object_fill_opacity)));
  }
  if (!level.signs.empty()) {
    LegendSection signs;
    signs.title = "Signs";
    signs.entries.push_back({"text sign (" + std::to_string(level.signs.size()) + "), arrow: facing",
                             with_alpha(kSignColor), kSignColor, SwatchKind::kLine});
    legend.sections.push_back(std::move(signs));
  }
  return legend;
}

Canvas make_map_canvas(const Level& level, const RenderOptions& options, const Legend& legend,
                       const std::string& title) {
  check_options(options);
  const OccupancyGrid& grid = grid_of(level);
  const Layout l = layout_for(options);
  const int map_w = grid.width_px() * options.scale;
  const int map_h = grid.height_px() * options.scale;
  Margins m{l.pad_px, l.pad_px, l.pad_px, l.pad_px};
  int min_width = 0;  // of what is drawn above and below the map
  if (options.title) {
    const cv::Size t = Canvas::text_size(title, l.title);
    m.top_px += t.height + l.pad_px;
    min_width = t.width;
  }
  const cv::Size legend_px = legend_size(legend, l.legend);
  if (legend_px.area() > 0) m.right_px += legend_px.width + l.pad_px;
  if (options.scale_bar) {
    const ScaleBar bar = scale_bar_for(options.scale / grid.resolution_m_per_px(), map_w);
    m.bottom_px += scale_bar_height(bar, l.bar) + l.pad_px;
    TextStyle label;
    label.font_scale = l.bar.font_scale;
    min_width =
        std::max(min_width, bar.length_px + l.bar.label_gap_px + Canvas::text_size(bar.label, label).width);
  }
  m.right_px = std::max(m.right_px, min_width + l.pad_px - map_w);
  m.bottom_px = std::max(m.bottom_px, legend_px.height + l.pad_px - map_h);
  return Canvas(grid, options.scale, m);
}

void draw_map_content(Canvas& canvas, const SemanticMap& map, const Level& level,
                      const RenderOptions& options) {
  const OccupancyGrid& grid = grid_of(level);
  const Layout l = layout_for(options);
  canvas.draw_floor_plan(grid);
  // Id order, so that the same map gives the same picture whatever order its lists are in.
  std::vector<const Room*> rooms;
  for (const Room& r : level.rooms) rooms.push_back(&r);
  std::stable_sort(rooms.begin(), rooms.end(), [](const Room* a, const Room* b) { return a->id < b->id; });
  std::vector<const Object*> objects;
  for (const Object& o : level.objects) objects.push_back(&o);
  std::stable_sort(objects.begin(), objects.end(),
                   [](const Object* a, const Object* b) { return a->id < b->id; });
  const uint8_t tint = alpha_from_opacity(options.room_tint_opacity);
  for (const Room* r : rooms) canvas.fill_polygon(r->region, with_alpha(room_color(map, *r), tint));
  // Walls and unknown space again over the tints: rooms are tinted on free space only.
  canvas.draw_floor_plan(grid, {.paint_free = false});
  const uint8_t fill = alpha_from_opacity(options.object_fill_opacity);
  const int outline_px = std::max(1, scaled(l.ui, 1));
  for (const Object* o : objects) {
    const Rgb c = class_color(map, o->class_name);
    canvas.fill_rect(o->rect, with_alpha(c, fill));
    // LiDAR obstacles (their outlines are in the beam-end model's distance transform) get an
    // outline kObstacleOutline times as thick.
    const int thickness = is_lidar_obstacle(map, *o) ? kObstacleOutline * outline_px : outline_px;
    canvas.outline_rect(o->rect, with_alpha(c), thickness);
  }
  // A sign: a plaque along its wall and an arrow the way it faces, towards its readers.
  for (const Sign& s : level.signs) {
    const Point2 facing(std::cos(s.facing_rad), std::sin(s.facing_rad));
    const Point2 along(-facing.y(), facing.x());
    canvas.line(s.position - 0.2 * along, s.position + 0.2 * along, with_alpha(kSignColor), 3 * outline_px);
    canvas.arrow(s.position, s.position + 0.45 * facing, with_alpha(kSignColor), outline_px, scaled(l.ui, 5));
  }
  if (!options.room_labels) return;
  for (const Room* r : rooms) {
    if (r->region.size() >= 3) draw_room_label(canvas, *r, l);
  }
}

void draw_map_annotations(Canvas& canvas, const std::string& title, const Legend& legend,
                          const RenderOptions& options) {
  const Layout l = layout_for(options);
  const cv::Rect area = canvas.map_area_px();
  canvas.outline_rect_px({area.x - 1, area.y - 1, area.width + 2, area.height + 2}, {128, 128, 128, 255}, 1);
  if (options.title) canvas.text_px({area.x, l.pad_px}, title, l.title);
  draw_legend(canvas, {area.x + area.width + l.pad_px, area.y}, legend, l.legend);
  if (options.scale_bar) {
    const ScaleBar bar = scale_bar_for(canvas.px_per_m(), area.width);
    const int bottom = area.y + area.height + l.pad_px + l.bar.tick_height_px + l.bar.bar_height_px - 1;
    draw_scale_bar(canvas, {area.x, bottom}, bar, l.bar);
  }
}

cv::Mat render_map(const SemanticMap& map, const Level& level, const RenderOptions& options) {
  const Legend legend = map_legend(map, level, options);
  const std::string title = options.title_text.empty() ? default_title(map, level) : options.title_text;
  Canvas canvas = make_map_canvas(level, options, legend, title);
  draw_map_content(canvas, map, level, options);
  draw_map_annotations(canvas, title, legend, options);
  return canvas.image().clone();
}

Point2 label_point(const Polygon& polygon) {
  if (polygon.empty()) return Point2::Zero();
  const Rect box = bounding_box(polygon);
  const double area = signed_area(polygon);
  Point2 c = box.center();
  if (std::abs(area) > 1e-12) {
    double cx = 0.0, cy = 0.0;
    for (size_t i = 0, n = polygon.size(); i < n; ++i) {
      const Point2& a = polygon[i];
      const Point2& b = polygon[(i + 1) % n];
      const double cross = a.x() * b.y() - b.x() * a.y();
      cx += (a.x() + b.x()) * cross;
      cy += (a.y() + b.y()) * cross;
    }
    c = {cx / (6.0 * area), cy / (6.0 * area)};
  }
  if (contains(polygon, c)) return c;
  std::vector<double> xs;
  for (size_t i = 0, n = polygon.size(), j = n - 1; i < n; j = i++) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[j];
    if ((a.y() > c.y()) != (b.y() > c.y()))
      xs.push_back(a.x() + (b.x() - a.x()) * (c.y() - a.y()) / (b.y() - a.y()));
  }
  std::sort(xs.begin(), xs.end());
  double best = -1.0;
  Point2 at = polygon.front();
  for (size_t k = 0; k + 1 < xs.size(); k += 2) {
    if (xs[k + 1] - xs[k] > best) {
      best = xs[k + 1] - xs[k];
      at = {(xs[k] + xs[k + 1]) / 2.0, c.y()};
    }
  }
  return at;
}

}  // namespace floorcue
