// MAPhisto import, part 1: floor.config's classes, categories, rooms and objects, the merge of
// objects listed in several rooms, and id repair. See maphisto.hpp for the format.
#include <algorithm>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <tuple>
#include <utility>
#include <vector>

#include <opencv2/imgcodecs.hpp>  // IMREAD_COLOR

#include "core/common/atomic_write.hpp"
#include "core/common/json_text.hpp"
#include "core/common/pose2.hpp"
#include "core/map/image_file.hpp"
#include "core/map/maphisto.hpp"
#include "core/map/maphisto_reader.hpp"

namespace floorcue {

namespace fs = std::filesystem;
using maphisto_detail::ConfigReader;
using maphisto_detail::Json;

namespace {

std::string ptr(const std::string& base, size_t index) { return json_pointer_append(base, index); }

std::string pixels_text(const PixelRect& px) {
  return "[" + std::to_string(px[0]) + ", " + std::to_string(px[1]) + ", " + std::to_string(px[2]) + ", " +
         std::to_string(px[3]) + "]";
}

// One object as listed inside one room of floor.config.
struct Listing {
  size_t room_index = 0;
  std::string pointer;
  std::string class_name;
  PixelRect px{};  // normalized (x1 <= x2, y1 <= y2), inclusive
  std::optional<int> id;
};

struct RoomsRead {
  std::vector<Room> rooms;
  std::vector<std::optional<int>> room_ids;
  std::vector<Listing> listings;
};

fs::path resolve_config(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    const fs::path config = path / kMaphistoConfigName;
    if (!fs::is_regular_file(config, ec)) {
      throw Error(std::string("not a MAPhisto folder: no ") + kMaphistoConfigName + " in it",
                  {path.string()});
    }
    return config;
  }
  if (!fs::exists(path, ec)) throw Error("no such file or folder", {path.string()});
  return path;
}

// semantic.classes / semantic.categories: names in file order; a repeated name means the same entry.
std::vector<std::string> read_names(ConfigReader& r, const Json& list, const std::string& p,
                                    const char* what) {
  r.array(list, p, what);
  std::vector<std::string> names;
  for (size_t i = 0; i < list.size(); ++i) {
    std::string name = r.string(list[i], ptr(p, i), what);
    if (name.empty()) r.fail(ptr(p, i), std::string("empty name in ") + what);
    if (std::find(names.begin(), names.end(), name) != names.end()) {
      r.warn(ptr(p, i), "\"" + name + "\" appears twice in " + what + "; both indices mean the same entry");
    }
    names.push_back(std::move(name));
  }
  return names;
}

// The class indices whose objects are LiDAR obstacles: semantic.augmentedClasses (written by
// floorcue's export), else hsmcl's hard-coded index 9 (see maphisto.hpp).
std::vector<bool> read_lidar_obstacles(ConfigReader& r, const Json& semantic, size_t classes) {
  std::vector<bool> out(classes, false);
  const Json* list = r.member(semantic, "/semantic", "augmentedClasses");
  if (list == nullptr) {
    if (classes > static_cast<size_t>(kHsmclAugmentedClass))
      out[static_cast<size_t>(kHsmclAugmentedClass)] = true;
    return out;
  }
  const std::string p = "/semantic/augmentedClasses";
  r.array(*list, p, "class indices");
  for (size_t i = 0; i < list->size(); ++i) {
    const int index = r.integer((*list)[i], ptr(p, i), "class index");
    if (index < 0 || static_cast<size_t>(index) >= classes) {
      r.warn(ptr(p, i), "class index " + std::to_string(index) + " out of range: semantic.classes has " +
                            std::to_string(classes) + " entries; ignored");
      continue;
    }
    out[static_cast<size_t>(index)] = true;
  }
  return out;
}

std::vector<std::string> read_categories(ConfigReader& r, const Json& semantic) {
  if (const Json* c = r.member(semantic, "/semantic", "categories")) {
    return read_names(r, *c, "/semantic/categories", "room categories");
  }
  r.warn("/semantic",
         "no semantic.categories; using the paper's four (office, corridor, kitchen, reception)");
  return default_categories();
}

std::string read_category(ConfigReader& r, const Json& room, const std::string& p,
                          const std::vector<std::string>& categories) {
  const Json* v = r.member(room, p, "purpose");
  if (v == nullptr) {
    r.warn(p, "room has no purpose (category index); it gets no category");
    return "";
  }
  if (v->is_string()) {
    const std::string name = v->get<std::string>();
    if (std::find(categories.begin(), categories.end(), name) == categories.end()) {
      r.fail(p + "/purpose", "purpose \"" + name + "\" is not one of semantic.categories");
    }
    r.warn(p + "/purpose",
           "purpose is the name \"" + name + "\"; MAPhisto and hsmcl expect a category index");
    return name;
  }
  const int index = r.integer(*v, p + "/purpose", "category index");
  if (index == -1) return "";  // hsmcl's "no category" (its background room)
  if (index < 0 || static_cast<size_t>(index) >= categories.size()) {
    r.fail(p + "/purpose", "category index " + std::to_string(index) +
                               " out of range: semantic.categories has " + std::to_string(categories.size()) +
                               " entries");
  }
  return categories[static_cast<size_t>(index)];
}

Listing read_object(ConfigReader& r, const Json& o, const std::string& p, size_t room_index,
                    const std::vector<std::string>& class_names, const OccupancyGrid& grid) {
  Listing l;
  l.room_index = room_index;
  l.pointer = p;
  const int label = r.integer(r.require(o, p, "semLabel"), p + "/semLabel", "class index");
  if (label < 0 || static_cast<size_t>(label) >= class_names.size()) {
    r.fail(p + "/semLabel", "class index " + std::to_string(label) + " out of range: semantic.classes has " +
                                std::to_string(class_names.size()) + " entries");
  }
  l.class_name = class_names[static_cast<size_t>(label)];
  const Json& pos = r.array(r.require(o, p, "position"), p + "/position", "[x1, y1, x2, y2] in pixels");
  if (pos.size() != 4) r.fail(p + "/position", "position must have 4 pixel coordinates [x1, y1, x2, y2]");
  PixelRect raw{};
  for (size_t k = 0; k < 4; ++k) raw[k] = r.integer(pos[k], ptr(p + "/position", k), "pixel coordinate");
  if (const Json* id = r.member(o, p, "id")) l.id = r.integer(*id, p + "/id", "object id");
  l.px = {std::min(raw[0], raw[2]), std::min(raw[1], raw[3]), std::max(raw[0], raw[2]),
          std::max(raw[1], raw[3])};
  if (l.px != raw) {
    r.warn(p + "/position",
           "inverted rectangle " + pixels_text(raw) + " (dragged towards the top or left); read as " +
               pixels_text(l.px),
           std::nullopt, l.id);
  }
  if (l.px[0] < 0 || l.px[1] < 0 || l.px[2] >= grid.width_px() || l.px[3] >= grid.height_px()) {
    r.warn(p + "/position",
           "rectangle " + pixels_text(l.px) + " reaches outside the " + std::to_string(grid.width_px()) +
               " x " + std::to_string(grid.height_px()) + " px image",
           std::nullopt, l.id);
  }
  return l;
}

RoomsRead read_rooms(ConfigReader& r, const Json& doc, const std::vector<std::string>& class_names,
                     const std::vector<std::string>& categories, const OccupancyGrid& grid) {
  RoomsRead out;
  const Json& rooms = r.array(r.require(doc, "", "rooms"), "/rooms", "rooms");
  for (size_t i = 0; i < rooms.size(); ++i) {
    const std::string p = ptr("/rooms", i);
    const Json& room = rooms[i];
    if (!room.is_object()) r.fail(p, "expected a room object with name, purpose, id and objects");
    Room rm;
    if (const Json* name = r.member(room, p, "name")) {
      rm.name = r.string(*name, p + "/name", "room name");
      if (rm.name == kMaphistoUnnamedRoom) rm.name.clear();
    }
    rm.category = read_category(r, room, p, categories);
    std::optional<int> id;
    if (const Json* v = r.member(room, p, "id")) id = r.integer(*v, p + "/id", "room id");
    const Json* objects = r.member(room, p, "objects");
    if (objects == nullptr) {
      r.warn(p, "room has no objects list");
    } else {
      r.array(*objects, p + "/objects", "objects");
      for (size_t k = 0; k < objects->size(); ++k) {
        out.listings.push_back(read_object(r, (*objects)[k], ptr(p + "/objects", k), i, class_names, grid));
      }
    }
    out.rooms.push_back(std::move(rm));
    out.room_ids.push_back(id);
  }
  return out;
}

// Ids: the first holder of an id keeps it; a repeated, negative or missing id is replaced by a
// fresh one above every id in the file. `what(i)` names element i in the messages.
template <typename What>
std::vector<int> repair_ids(ConfigReader& r, const std::vector<std::optional<int>>& ids,
                            const std::vector<std::string>& pointers, const char* kind, What what) {
  int next = 0;
  for (const auto& id : ids) next = std::max(next, id.value_or(-1) + 1);
  std::map<int, size_t> holder;
  std::vector<int> out;
  for (size_t i = 0; i < ids.size(); ++i) {
    const std::string p = pointers[i] + "/id";
    if (ids[i] && *ids[i] >= 0 && holder.emplace(*ids[i], i).second) {
      out.push_back(*ids[i]);
      continue;
    }
    const int fresh = next++;
    std::string why;
    if (!ids[i]) {
      why = std::string(kind) + " has no id";
    } else if (*ids[i] < 0) {
      why = std::string(kind) + " id " + std::to_string(*ids[i]) + " is negative";
    } else {
      const size_t first = holder.at(*ids[i]);
      why = std::string(kind) + " id " + std::to_string(*ids[i]) + " is already used by " + what(first) +
            " (" + pointers[first] + ")";
    }
    r.warn(p, why + "; " + what(i) + " gets id " + std::to_string(fresh));
    out.push_back(fresh);
  }
  return out;
}

// MAPhisto lists an object in every room it is in, with an id that is unique only per room:
// identical rectangles of the same class are one object. Listings with the same id are the
// format's convention (and what export writes); different ids are reported.
std::vector<Listing> merge_listings(ConfigReader& r, const std::vector<Listing>& listings) {
  std::vector<Listing> kept;
  std::map<std::tuple<std::string, int, int, int, int>, size_t> index;
  for (const Listing& l : listings) {
    const auto key = std::make_tuple(l.class_name, l.px[0], l.px[1], l.px[2], l.px[3]);
    const auto [it, added] = index.emplace(key, kept.size());
    if (added) {
      kept.push_back(l);
      continue;
    }
    const Listing& first = kept[it->second];
    const std::string same = l.class_name + " " + pixels_text(l.px);
    if (first.room_index == l.room_index) {
      r.warn(l.pointer, same + " is listed twice in rooms[" + std::to_string(l.room_index) + "] (" +
                            first.pointer + "); kept once");
    } else if (first.id != l.id) {
      const auto id_text = [](const std::optional<int>& id) {
        return id ? std::to_string(*id) : std::string("none");
      };
      r.warn(l.pointer, "the same " + same + " is listed in rooms[" + std::to_string(first.room_index) +
                            "] (id " + id_text(first.id) + ") and rooms[" + std::to_string(l.room_index) +
                            "] (id " + id_text(l.id) + "); merged into one object with id " +
                            id_text(first.id));
    }
  }
  return kept;
}

// An object listed in a room should cover some of that room's roomseg pixels.
void check_listing_rooms(ConfigReader& r, const std::vector<Listing>& listings, const cv::Mat& labels) {
  if (labels.empty()) return;
  for (const Listing& l : listings) {
    const int x1 = std::max(l.px[0], 0), y1 = std::max(l.px[1], 0);
    const int x2 = std::min(l.px[2], labels.cols - 1), y2 = std::min(l.px[3], labels.rows - 1);
    const int want = static_cast<int>(l.room_index) + 1;
    bool hit = false;
    for (int y = y1; y <= y2 && !hit; ++y) {
      for (int x = x1; x <= x2 && !hit; ++x) hit = labels.at<int32_t>(y, x) == want;
    }
    if (!hit) {
      r.warn(l.pointer,
             l.class_name + " " + pixels_text(l.px) + " is listed in rooms[" + std::to_string(l.room_index) +
                 "] but covers none of its roomseg pixels (value " + std::to_string(want) + ")",
             std::nullopt, l.id);
    }
  }
}

std::string read_level_id(ConfigReader& r, const Json& doc) {
  const Json* name = r.member(doc, "", "name");
  std::string id;
  if (name != nullptr && name->is_number_integer()) id = name->dump();
  if (name != nullptr && name->is_string()) id = name->get<std::string>();
  if (id.empty()) r.warn(name == nullptr ? "" : "/name", "no floor name; the level gets id \"0\"");
  return id.empty() ? "0" : id;
}

void add_objects(ConfigReader& r, const std::vector<Listing>& kept, const OccupancyGrid& grid, Level& level) {
  std::vector<std::optional<int>> ids;
  std::vector<std::string> pointers;
  for (const Listing& l : kept) {
    ids.push_back(l.id);
    pointers.push_back(l.pointer);
  }
  const auto what = [&](size_t i) { return "the " + kept[i].class_name + " " + pixels_text(kept[i].px); };
  const std::vector<int> fixed = repair_ids(r, ids, pointers, "object", what);
  for (size_t i = 0; i < kept.size(); ++i) {
    level.objects.push_back({fixed[i], kept[i].class_name, maphisto_pixels_to_world(kept[i].px, grid)});
  }
}

// hsmcl's TextMaps/<room name>.png (PlaceRecognition.cpp in the paper's code): red = the text's
// footprint, blue = where it can be read from, green = the heading a robot must face to read
// it (0..255 for -pi..pi), taken at the first blue pixel as the code does. Each becomes a sign
// of its room at the footprint's centre, facing the heading's opposite (towards its reader);
// the readable area is floorcue's own (sign_reading.hpp), so the blue extent is not kept.
void read_text_maps(const fs::path& folder, Level& level, Diagnostics& warnings) {
  const fs::path dir = folder / "TextMaps";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  const OccupancyGrid& grid = level.floor_plan.grid;
  int next_id = 1;
  const auto warn = [&](const fs::path& file, const std::string& message) {
    Diagnostic d;
    d.rule = "IMPORT";
    d.message = message;
    d.where.file = file.string();
    warnings.push_back(std::move(d));
  };
  for (const Room& room : level.rooms) {
    if (room.name.empty()) continue;
    const fs::path file = dir / (room.name + ".png");
    if (!fs::exists(file, ec)) continue;
    cv::Mat image;
    try {
      image = read_image_file(file, cv::IMREAD_COLOR);
    } catch (const Error& e) {
      warn(file, e.message() + "; room \"" + room.name + "\" gets no sign from it");
      continue;
    }
    if (image.empty()) {
      warn(file, "not a readable image; room \"" + room.name + "\" gets no sign from it");
      continue;
    }
    if (image.cols != grid.width_px() || image.rows != grid.height_px()) {
      warn(file, "is " + std::to_string(image.cols) + " x " + std::to_string(image.rows) + " px, the floor plan " +
                     std::to_string(grid.width_px()) + " x " + std::to_string(grid.height_px()) +
                     "; room \"" + room.name + "\" gets no sign from it");
      continue;
    }
    Point2 sum(0, 0);
    int footprint = 0;
    std::optional<int> heading;
    for (int r = 0; r < image.rows; ++r) {
      for (int c = 0; c < image.cols; ++c) {
        const cv::Vec3b bgr = image.at<cv::Vec3b>(r, c);
        if (bgr[2] != 0) {
          sum += grid.cell_center(c, r);
          ++footprint;
        }
        if (!heading && bgr[0] != 0) heading = bgr[1];
      }
    }
    if (footprint == 0 || !heading) {
      warn(file, std::string("has no ") + (footprint == 0 ? "text footprint (red)" : "readable area (blue)") +
                     "; room \"" + room.name + "\" gets no sign from it");
      continue;
    }
    const double robot_heading = static_cast<double>(*heading) / 255.0 * 2.0 * std::numbers::pi - std::numbers::pi;
    level.signs.push_back({next_id++, room.id, "", sum / footprint, wrap_angle(robot_heading + std::numbers::pi)});
  }
}

}  // namespace

MaphistoImport import_maphisto(const fs::path& path) {
  const fs::path config = resolve_config(path);
  const std::string text = read_file(config);
  const Json doc = parse_json(text, config.string());
  MaphistoImport out;
  ConfigReader r(config, text, out.warnings);
  if (!doc.is_object()) r.fail("", "expected a JSON object (MAPhisto floor.config)");

  Level level;
  level.id = read_level_id(r, doc);
  level.floor_plan = maphisto_detail::read_floor_plan(r, doc);
  const OccupancyGrid& grid = level.floor_plan.grid;

  const Json& semantic = r.require(doc, "", "semantic");
  const std::vector<std::string> class_names =
      read_names(r, r.require(semantic, "/semantic", "classes"), "/semantic/classes", "object classes");
  std::vector<std::string> categories = read_categories(r, semantic);
  const std::vector<bool> obstacles = read_lidar_obstacles(r, semantic, class_names.size());
  RoomsRead read = read_rooms(r, doc, class_names, categories, grid);

  std::vector<std::string> room_pointers;
  for (size_t i = 0; i < read.rooms.size(); ++i) room_pointers.push_back(ptr("/rooms", i));
  const auto room_what = [](size_t i) { return "rooms[" + std::to_string(i) + "]"; };
  const std::vector<int> room_ids = repair_ids(r, read.room_ids, room_pointers, "room", room_what);
  for (size_t i = 0; i < read.rooms.size(); ++i) {
    read.rooms[i].id = room_ids[i];
    out.room_pointers[room_ids[i]] = room_pointers[i];
  }

  const cv::Mat labels = maphisto_detail::read_room_labels(r, doc, grid);
  if (!labels.empty()) maphisto_detail::assign_room_regions(r, labels, grid, read.rooms);
  check_listing_rooms(r, read.listings, labels);
  add_objects(r, merge_listings(r, read.listings), grid, level);
  level.rooms = std::move(read.rooms);
  const fs::path folder = fs::absolute(config).parent_path();
  read_text_maps(folder, level, out.warnings);

  SemanticMap& map = out.map;
  map.name = folder.filename().string();
  for (size_t c = 0; c < class_names.size(); ++c) {
    ObjectClass* known = map.find_class(class_names[c]);
    if (known == nullptr) {
      map.classes.push_back(default_class_for(class_names[c]));
      map.classes.back().lidar_obstacle = obstacles[c];
    } else if (obstacles[c]) {
      known->lidar_obstacle = true;  // a name listed twice: either index marks it
    }
  }
  for (std::string& c : categories) {
    if (std::find(map.categories.begin(), map.categories.end(), c) == map.categories.end()) {
      map.categories.push_back(std::move(c));
    }
  }
  map.levels.push_back(std::move(level));
  map.sort_elements();
  return out;
}

}  // namespace floorcue
