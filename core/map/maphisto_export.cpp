// MAPhisto export: one level of a SemanticMap as a folder that Maphisto edits and hsmcl's
// localizer loads. See maphisto.hpp for the format and the pixel convention.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/common/atomic_write.hpp"
#include "core/common/pose2.hpp"
#include "core/map/image_codec.hpp"
#include "core/map/maphisto.hpp"
#include "core/signs/sign_reading.hpp"
#include "core/map/region_raster.hpp"

namespace floorcue {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

constexpr int kMaxRooms = 255;  // roomseg.png is 8-bit: value = room index + 1

struct ExportContext {
  const SemanticMap& map;
  const Level& level;
  int level_index = 0;
  OccupancyGrid grid;
  MapServerParams params;
  std::vector<const Room*> rooms;  // sorted by id; index + 1 = roomseg value
  cv::Mat labels;                  // CV_32S roomseg values
  Diagnostics notes;

  void note(Severity severity, std::string message, std::optional<int> room_id = {},
            std::optional<int> object_id = {}) {
    Diagnostic d;
    d.rule = "EXPORT";
    d.severity = severity;
    d.message = std::move(message);
    d.level = level_index;
    d.room_id = room_id;
    d.object_id = object_id;
    notes.push_back(std::move(d));
  }
};

// Compressed as cv::imencode does by default, as the MAPhisto tool writes its images.
void write_png(const fs::path& path, const cv::Mat& img) {
  write_file_atomic(path, encode_png_bytes(img, PngCompression{.fast = true}));
}

// Room labels (index + 1) painted from the regions (pixel centre inside the polygon).
void paint_rooms(ExportContext& cx) {
  std::vector<std::pair<int, Polygon>> regions;
  for (size_t i = 0; i < cx.rooms.size(); ++i)
    regions.emplace_back(static_cast<int>(i) + 1, cx.rooms[i]->region);
  cx.labels = rasterize_polygons(regions, cx.grid);
  std::vector<int> count(cx.rooms.size() + 1, 0);
  for (int y = 0; y < cx.labels.rows; ++y) {
    for (int x = 0; x < cx.labels.cols; ++x) ++count[static_cast<size_t>(cx.labels.at<int32_t>(y, x))];
  }
  for (size_t i = 0; i < cx.rooms.size(); ++i) {
    if (count[i + 1] > 0) continue;
    cx.note(Severity::kWarning,
            "room " + std::to_string(cx.rooms[i]->id) + " covers no pixel centre; it has no roomseg pixels",
            cx.rooms[i]->id);
  }
}

PixelRect clip(const PixelRect& px, const cv::Mat& img) {
  return {std::max(px[0], 0), std::max(px[1], 0), std::min(px[2], img.cols - 1),
          std::min(px[3], img.rows - 1)};
}

// Roomseg values an object's pixels overlap; the nearest room when none (MAPhisto keeps every
// object inside a room, and hsmcl paints its class masks from the rooms' objects).
std::set<int> rooms_of(ExportContext& cx, const Object& o, const PixelRect& px) {
  std::set<int> found;
  const PixelRect c = clip(px, cx.labels);
  for (int y = c[1]; y <= c[3]; ++y) {
    for (int x = c[0]; x <= c[2]; ++x) {
      if (const int v = cx.labels.at<int32_t>(y, x); v > 0) found.insert(v);
    }
  }
  if (!found.empty()) return found;
  long best_d2 = std::numeric_limits<long>::max();
  int best = 1;  // no room has pixels at all: the first room
  for (int y = 0; y < cx.labels.rows; ++y) {
    for (int x = 0; x < cx.labels.cols; ++x) {
      const int v = cx.labels.at<int32_t>(y, x);
      if (v == 0) continue;
      const long dx = std::max({px[0] - x, 0, x - px[2]});
      const long dy = std::max({px[1] - y, 0, y - px[3]});
      const long d2 = dx * dx + dy * dy;
      if (d2 < best_d2 || (d2 == best_d2 && v < best)) {
        best_d2 = d2;
        best = v;
      }
    }
  }
  const Room* room = cx.rooms[static_cast<size_t>(best - 1)];
  cx.note(Severity::kInfo,
          "object " + std::to_string(o.id) + " (" + o.class_name +
              ") lies in no room; listed in the nearest, room " + std::to_string(room->id),
          room->id, o.id);
  return {best};
}

// Per room (by roomseg value - 1), the objects listed in it as (id, semLabel, pixels).
struct ListedObject {
  int id;
  int class_index;
  PixelRect px;
};

std::vector<std::vector<ListedObject>> list_objects(ExportContext& cx, std::vector<cv::Mat>& masks) {
  std::vector<const Object*> objects;
  for (const Object& o : cx.level.objects) objects.push_back(&o);
  std::sort(objects.begin(), objects.end(), [](const Object* a, const Object* b) { return a->id < b->id; });
  std::vector<std::vector<ListedObject>> per_room(cx.rooms.size());
  int snapped = 0;
  double max_shift_m = 0.0;
  for (const Object* o : objects) {
    const int cls = cx.map.class_index(o->class_name);
    if (cls < 0)
      throw Error("object " + std::to_string(o->id) + " has class \"" + o->class_name +
                  "\", which is not in the map's classes; MAPhisto stores a class index");
    const Rect& r = o->rect;
    if (!std::isfinite(r.x_min_m) || !std::isfinite(r.x_max_m) || !std::isfinite(r.y_min_m) ||
        !std::isfinite(r.y_max_m)) {
      throw Error("object " + std::to_string(o->id) + " has a rectangle that is not finite numbers");
    }
    if (r.x_min_m > r.x_max_m || r.y_min_m > r.y_max_m) {
      cx.note(Severity::kWarning,
              "object " + std::to_string(o->id) + " has an inverted rectangle; written normalized",
              std::nullopt, o->id);
    }
    const PixelRect px = world_to_maphisto_pixels(r, cx.grid);
    const Rect back = maphisto_pixels_to_world(px, cx.grid);
    const Rect n = r.normalized();
    const double shift = std::max({std::abs(back.x_min_m - n.x_min_m), std::abs(back.x_max_m - n.x_max_m),
                                   std::abs(back.y_min_m - n.y_min_m), std::abs(back.y_max_m - n.y_max_m)});
    if (shift > 1e-6) {
      ++snapped;
      max_shift_m = std::max(max_shift_m, shift);
    }
    for (const int v : rooms_of(cx, *o, px)) per_room[static_cast<size_t>(v - 1)].push_back({o->id, cls, px});
    const PixelRect c = clip(px, masks[static_cast<size_t>(cls)]);
    if (c[0] <= c[2] && c[1] <= c[3]) {
      cv::rectangle(masks[static_cast<size_t>(cls)], cv::Point(c[0], c[1]), cv::Point(c[2], c[3]), 255,
                    cv::FILLED);
    }
  }
  if (snapped > 0) {
    cx.note(Severity::kInfo, std::to_string(snapped) +
                                 " object rectangles were snapped to whole pixels (largest edge shift " +
                                 std::to_string(max_shift_m) + " m)");
  }
  return per_room;
}

Json map_block(const MapServerParams& p, const std::string& image) {
  Json m;
  m["type"] = "GMap";
  m["image"] = image;
  m["resolution"] = p.resolution_m_per_px;
  m["origin"] = {p.origin_x_m, p.origin_y_m, p.origin_yaw_rad};
  m["negate"] = p.negate ? 1 : 0;
  m["occupied_thresh"] = p.occupied_thresh;
  m["free_thresh"] = p.free_thresh;
  if (p.mode != MapMode::kTrinary) m["mode"] = to_string(p.mode);
  return m;
}

Json floor_config(const ExportContext& cx, const std::string& image,
                  const std::vector<std::vector<ListedObject>>& per_room) {
  Json doc;
  doc["name"] = cx.level.id;
  doc["roomSeg"] = kMaphistoRoomSegName;
  doc["map"] = map_block(cx.params, image);
  Json classes = Json::array();
  for (const ObjectClass& c : cx.map.classes) classes.push_back(c.name);
  doc["semantic"]["classes"] = classes;
  doc["semantic"]["categories"] = cx.map.categories;
  Json augmented = Json::array();
  for (size_t c = 0; c < cx.map.classes.size(); ++c) {
    if (cx.map.classes[c].lidar_obstacle) augmented.push_back(c);
  }
  doc["semantic"]["augmentedClasses"] = augmented;
  Json rooms = Json::array();
  for (size_t i = 0; i < cx.rooms.size(); ++i) {
    const Room& room = *cx.rooms[i];
    Json rj;
    rj["name"] = room.name.empty() ? kMaphistoUnnamedRoom : room.name;
    rj["purpose"] = room.category.empty() ? -1 : cx.map.category_index(room.category);
    rj["id"] = room.id;
    Json objects = Json::array();
    for (const ListedObject& o : per_room[i]) {
      objects.push_back(
          {{"semLabel", o.class_index}, {"position", {o.px[0], o.px[1], o.px[2], o.px[3]}}, {"id", o.id}});
    }
    rj["objects"] = objects;
    rooms.push_back(rj);
  }
  doc["rooms"] = rooms;
  return doc;
}

// An unmodified hsmcl paints class index 9 and nothing else (see maphisto.hpp).
void note_hsmcl_obstacles(ExportContext& cx) {
  std::string others;
  bool nine = false;
  for (size_t c = 0; c < cx.map.classes.size(); ++c) {
    if (!cx.map.classes[c].lidar_obstacle) continue;
    if (static_cast<int>(c) == kHsmclAugmentedClass) {
      nine = true;
    } else {
      others += (others.empty() ? "" : ", ") + cx.map.classes[c].name;
    }
  }
  const bool has_nine = cx.map.classes.size() > static_cast<size_t>(kHsmclAugmentedClass);
  if (others.empty() && (nine || !has_nine)) return;
  std::string msg = "hsmcl paints the objects of class index 9";
  msg += has_nine ? " (\"" + cx.map.classes[static_cast<size_t>(kHsmclAugmentedClass)].name + "\")" : "";
  msg += " into its map whatever the file says; semantic.augmentedClasses holds this map's LiDAR obstacle";
  msg += " classes (" + (others.empty() ? std::string("none") : others) + (nine ? " and index 9" : "") + ")";
  msg += ", which only a reader of that key uses";
  cx.note(Severity::kInfo, msg);
}

void check_exportable(const ExportContext& cx) {
  if (cx.rooms.size() > static_cast<size_t>(kMaxRooms)) {
    throw Error("level " + cx.level.id + " has " + std::to_string(cx.rooms.size()) +
                " rooms; roomseg.png holds at most 255");
  }
  if (cx.rooms.empty() && !cx.level.objects.empty()) {
    throw Error("level " + cx.level.id + " has objects but no rooms; MAPhisto stores objects inside rooms");
  }
  for (const Room* r : cx.rooms) {
    if (!r->category.empty() && cx.map.category_index(r->category) < 0) {
      throw Error("room " + std::to_string(r->id) + " has category \"" + r->category +
                  "\", which is not in the map's categories; MAPhisto stores a category index");
    }
  }
  for (const ObjectClass& c : cx.map.classes) {
    if (c.name.empty() || c.name == "." || c.name == ".." || c.name.find('/') != std::string::npos) {
      throw Error("class name \"" + c.name + "\" cannot be a file name (SemMaps/<class>.png)");
    }
  }
}

// The floor plan image: the original file's bytes when it exists (exact shades), otherwise the
// grid as a trinary map_saver image (and the parameters that read it back to the same cells).
std::string write_floor_plan(ExportContext& cx, const fs::path& dir) {
  const fs::path source = cx.map.base_dir() / cx.level.floor_plan.image;
  std::string name = fs::path(cx.level.floor_plan.image).filename().string();
  if (name.empty()) name = "floorplan.png";
  if (name == kMaphistoRoomSegName || name == kMaphistoConfigName) name = "floorplan_" + name;
  std::error_code ec;
  if (!cx.level.floor_plan.image.empty() && fs::is_regular_file(source, ec)) {
    write_file_atomic(dir / name, read_file(source));
  } else {
    name = fs::path(name).replace_extension(".png").string();
    save_occupancy_image(cx.grid, dir / name);
    const MapServerParams defaults;
    cx.params.negate = false;
    cx.params.mode = MapMode::kTrinary;
    cx.params.occupied_thresh = defaults.occupied_thresh;
    cx.params.free_thresh = defaults.free_thresh;
    cx.note(Severity::kInfo,
            "floor plan image " + source.string() + " not found; written from the grid as " + name);
  }
  cx.params.image = name;
  write_file_atomic(dir / (fs::path(name).stem().string() + ".yaml"), to_map_server_yaml(cx.params));
  return name;
}

}  // namespace

// Signs as hsmcl's TextMaps/<room name>.png (what read_text_maps() reads back): red = the
// sign's cell, blue = where it can be read from, green = the heading a reader faces (the
// sign's facing turned round, -pi..pi as 0..255). MAPhisto has one text per room, its name:
// a sign with its own text, or without a named room, or a room's second sign, is not written.
void write_text_maps(ExportContext& cx, const fs::path& dir) {
  std::set<int> written;
  for (const Sign& s : cx.level.signs) {
    const Room* room = cx.level.find_room(s.room_id);
    if (room == nullptr || room->name.empty() || !s.text.empty() || written.count(room->id) != 0) {
      cx.note(Severity::kWarning,
              "sign " + std::to_string(s.id) + " (\"" + cx.level.sign_text(s) + "\") is not exported: " +
                  "MAPhisto's TextMaps hold one sign per room, showing the room's name",
              room == nullptr ? std::nullopt : std::optional<int>(room->id));
      continue;
    }
    written.insert(room->id);
    cv::Mat img = cv::Mat::zeros(cx.grid.height_px(), cx.grid.width_px(), CV_8UC3);
    const double heading = wrap_angle(s.facing_rad + std::numbers::pi);
    const auto green =
        static_cast<uint8_t>(std::clamp(std::lround((heading + std::numbers::pi) / (2.0 * std::numbers::pi) * 255.0), 0L, 255L));
    const auto width = static_cast<size_t>(cx.grid.width_px());
    for (const size_t cell : readable_cells(cx.grid, s, {})) {
      img.at<cv::Vec3b>(static_cast<int>(cell / width), static_cast<int>(cell % width)) = {255, green, 0};
    }
    const Eigen::Vector2i at = cx.grid.world_to_cell(s.position);
    if (cx.grid.contains(at.x(), at.y())) img.at<cv::Vec3b>(at.y(), at.x())[2] = 255;
    std::error_code ec;
    fs::create_directories(dir / "TextMaps", ec);
    if (ec) throw Error("cannot create folder: " + ec.message(), {(dir / "TextMaps").string()});
    write_png(dir / "TextMaps" / (room->name + ".png"), img);
  }
}

Diagnostics export_maphisto(const SemanticMap& map, size_t level_index, const fs::path& dir) {
  if (level_index >= map.levels.size()) {
    throw Error("level index " + std::to_string(level_index) + " out of range: the map has " +
                std::to_string(map.levels.size()) + " levels");
  }
  const Level& level = map.levels[level_index];
  ExportContext cx{
      map, level, static_cast<int>(level_index), level.floor_plan.grid, level.floor_plan.params, {}, {}, {}};
  if (cx.grid.empty()) {
    cx.grid = load_occupancy_grid(map.base_dir() / level.floor_plan.image, level.floor_plan.params);
  }
  for (const Room& r : level.rooms) cx.rooms.push_back(&r);
  std::sort(cx.rooms.begin(), cx.rooms.end(), [](const Room* a, const Room* b) { return a->id < b->id; });
  check_exportable(cx);
  note_hsmcl_obstacles(cx);

  paint_rooms(cx);
  std::vector<cv::Mat> masks(map.classes.size());
  for (cv::Mat& m : masks) m = cv::Mat::zeros(cx.grid.height_px(), cx.grid.width_px(), CV_8UC1);
  const auto per_room = list_objects(cx, masks);

  std::error_code ec;
  fs::create_directories(dir / "SemMaps", ec);
  if (ec) throw Error("cannot create folder: " + ec.message(), {(dir / "SemMaps").string()});
  for (size_t c = 0; c < masks.size(); ++c)
    write_png(dir / "SemMaps" / (map.classes[c].name + ".png"), masks[c]);
  cv::Mat roomseg;
  cx.labels.convertTo(roomseg, CV_8U);
  write_png(dir / kMaphistoRoomSegName, roomseg);
  write_text_maps(cx, dir);
  const std::string image = write_floor_plan(cx, dir);
  // floor.config last: a folder with a floor.config always has the files it names.
  write_file_atomic(dir / kMaphistoConfigName, floor_config(cx, image, per_room).dump(2) + "\n");
  return cx.notes;
}

}  // namespace floorcue
