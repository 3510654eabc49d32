#include "core/map/native_format.hpp"

#include <cstdio>

#include "core/common/atomic_write.hpp"
#include "core/common/error.hpp"
#include "core/common/json_text.hpp"
#include "core/common/schema.hpp"

namespace floorcue {

namespace {

using Json = nlohmann::ordered_json;
constexpr const char* kSchema = "semantic-map.schema.json";

double canon(double v) { return round_to(v, kCanonicalDecimals); }

Json point_json(const Point2& p) { return Json::array({canon(p.x()), canon(p.y())}); }

Json floor_plan_json(const FloorPlan& fp) {
  const MapServerParams& p = fp.params;
  Json j = Json::object();
  j["image"] = fp.image;
  j["resolution"] = canon(p.resolution_m_per_px);
  j["origin"] = Json::array({canon(p.origin_x_m), canon(p.origin_y_m), canon(p.origin_yaw_rad)});
  j["negate"] = p.negate;
  j["occupied_thresh"] = canon(p.occupied_thresh);
  j["free_thresh"] = canon(p.free_thresh);
  j["mode"] = to_string(p.mode);
  return j;
}

Json level_json(const Level& level) {
  Json j = Json::object();
  j["id"] = level.id;
  if (!level.name.empty()) j["name"] = level.name;
  j["floor_plan"] = floor_plan_json(level.floor_plan);
  std::vector<const Room*> rooms;
  for (const Room& r : level.rooms) rooms.push_back(&r);
  std::stable_sort(rooms.begin(), rooms.end(), [](const Room* a, const Room* b) { return a->id < b->id; });
  Json rooms_json = Json::array();
  for (const Room* r : rooms) {
    Json rj = Json::object();
    rj["id"] = r->id;
    rj["name"] = r->name;
    rj["category"] = r->category;
    Json region = Json::array();
    for (const Point2& p : r->region) region.push_back(point_json(p));
    rj["region"] = region;
    rooms_json.push_back(rj);
  }
  j["rooms"] = rooms_json;
  std::vector<const Object*> objects;
  for (const Object& o : level.objects) objects.push_back(&o);
  std::stable_sort(objects.begin(), objects.end(),
                   [](const Object* a, const Object* b) { return a->id < b->id; });
  Json objects_json = Json::array();
  for (const Object* o : objects) {
    Json oj = Json::object();
    oj["id"] = o->id;
    oj["class"] = o->class_name;
    oj["rect"] = Json::array(
        {canon(o->rect.x_min_m), canon(o->rect.y_min_m), canon(o->rect.x_max_m), canon(o->rect.y_max_m)});
    objects_json.push_back(oj);
  }
  j["objects"] = objects_json;
  std::vector<const Sign*> signs;
  for (const Sign& s : level.signs) signs.push_back(&s);
  std::stable_sort(signs.begin(), signs.end(), [](const Sign* a, const Sign* b) { return a->id < b->id; });
  Json signs_json = Json::array();
  for (const Sign* s : signs) {
    Json sj = Json::object();
    sj["id"] = s->id;
    if (s->room_id >= 0) sj["room"] = s->room_id;
    if (!s->text.empty()) sj["text"] = s->text;
    sj["position"] = point_json(s->position);
    sj["facing"] = canon(s->facing_rad);
    signs_json.push_back(sj);
  }
  j["signs"] = signs_json;
  return j;
}

// Metadata is free-form; sorting keys recursively makes its output canonical too.
Json sorted(const Json& j) {
  if (j.is_object()) {
    std::vector<std::string> keys;
    for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
    std::sort(keys.begin(), keys.end());
    Json out = Json::object();
    for (const std::string& k : keys) out[k] = sorted(j.at(k));
    return out;
  }
  if (j.is_array()) {
    Json out = Json::array();
    for (const Json& e : j) out.push_back(sorted(e));
    return out;
  }
  return j;
}

Point2 point_from(const Json& j) { return {j.at(0).get<double>(), j.at(1).get<double>()}; }

FloorPlan floor_plan_from(const Json& j) {
  FloorPlan fp;
  fp.image = j.at("image").get<std::string>();
  MapServerParams& p = fp.params;
  p.image = fp.image;
  p.resolution_m_per_px = j.at("resolution").get<double>();
  const Json& origin = j.at("origin");
  p.origin_x_m = origin.at(0).get<double>();
  p.origin_y_m = origin.at(1).get<double>();
  p.origin_yaw_rad = origin.at(2).get<double>();
  p.negate = j.value("negate", false);
  p.occupied_thresh = j.value("occupied_thresh", 0.65);
  p.free_thresh = j.value("free_thresh", 0.196);
  p.mode = map_mode_from_string(j.value("mode", std::string("trinary")));
  return fp;
}

SemanticMap map_from(const Json& doc) {
  SemanticMap map;
  map.name = doc.value("name", std::string());
  if (doc.contains("metadata")) map.metadata = doc.at("metadata");
  for (const Json& c : doc.at("classes")) {
    ObjectClass oc;
    oc.name = c.at("name").get<std::string>();
    oc.color = rgb_from_hex(c.at("color").get<std::string>());
    if (c.contains("confidence_threshold"))
      oc.confidence_threshold = c.at("confidence_threshold").get<double>();
    oc.dynamic = c.value("dynamic", false);
    // Absent in files older than the flag: the paper's choice (storage only), as for new maps.
    oc.lidar_obstacle = c.value("lidar_obstacle", default_class_for(oc.name).lidar_obstacle);
    map.classes.push_back(oc);
  }
  for (const Json& c : doc.at("categories")) map.categories.push_back(c.get<std::string>());
  for (const Json& lj : doc.at("levels")) {
    Level level;
    level.id = lj.at("id").get<std::string>();
    level.name = lj.value("name", std::string());
    level.floor_plan = floor_plan_from(lj.at("floor_plan"));
    for (const Json& rj : lj.at("rooms")) {
      Room r;
      r.id = rj.at("id").get<int>();
      r.name = rj.value("name", std::string());
      r.category = rj.value("category", std::string());
      for (const Json& p : rj.at("region")) r.region.push_back(point_from(p));
      level.rooms.push_back(std::move(r));
    }
    for (const Json& oj : lj.at("objects")) {
      Object o;
      o.id = oj.at("id").get<int>();
      o.class_name = oj.at("class").get<std::string>();
      const Json& rect = oj.at("rect");
      o.rect = {rect.at(0).get<double>(), rect.at(1).get<double>(), rect.at(2).get<double>(),
                rect.at(3).get<double>()};
      level.objects.push_back(o);
    }
    for (const Json& sj : lj.value("signs", Json::array())) {
      Sign s;
      s.id = sj.at("id").get<int>();
      s.room_id = sj.value("room", -1);
      s.text = sj.value("text", std::string());
      s.position = point_from(sj.at("position"));
      s.facing_rad = sj.at("facing").get<double>();
      level.signs.push_back(std::move(s));
    }
    map.levels.push_back(std::move(level));
  }
  return map;
}

}  // namespace

std::string to_hex(const Rgb& c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c.r, c.g, c.b);
  return buf;
}

Rgb rgb_from_hex(const std::string& hex) {
  unsigned r = 0;
  unsigned g = 0;
  unsigned b = 0;
  if (hex.size() != 7 || hex[0] != '#' || std::sscanf(hex.c_str() + 1, "%2x%2x%2x", &r, &g, &b) != 3) {
    throw Error("colour must be \"#rrggbb\", got \"" + hex + "\"");
  }
  return {static_cast<uint8_t>(r), static_cast<uint8_t>(g), static_cast<uint8_t>(b)};
}

void migrate_semantic_map_json(Json& doc, const std::string& file) {
  if (!doc.is_object()) return;  // the schema reports it
  const Json& v = doc.contains("version") ? doc.at("version") : Json();
  if (!v.is_number_integer()) return;  // the schema reports it
  const int version = v.get<int>();
  if (version > SemanticMap::kVersion) {
    throw Error("map format version " + std::to_string(version) + " is newer than this floorcue reads (" +
                    std::to_string(SemanticMap::kVersion) + "); update floorcue",
                {file, 0, 0, "/version"});
  }
  // Each step upgrades version N to N + 1 in place; a change to the format adds `case N:`
  // here and bumps kVersion.
  for (int from = version; from < SemanticMap::kVersion; ++from) {
    switch (from) {
      case 1:  // 1 -> 2: levels have signs; a version 1 map has none
        if (doc.contains("levels") && doc.at("levels").is_array()) {
          for (Json& level : doc.at("levels")) {
            if (level.is_object() && !level.contains("signs")) level["signs"] = Json::array();
          }
        }
        break;
      default:
        break;
    }
    doc["version"] = from + 1;
  }
}

SemanticMap parse_semantic_map(std::string_view text, const std::filesystem::path& file,
                               const LoadOptions& options) {
  const std::string name = file.string();
  Json doc = parse_json(text, name);
  try {
    migrate_semantic_map_json(doc, name);
  } catch (const Error& e) {
    throw Error(e.message(), {name, JsonLineIndex(text).line_of(e.where().pointer), 0, e.where().pointer});
  }
  require_schema(doc, kSchema, name, text);
  SemanticMap map;
  const JsonLineIndex lines(text);
  try {
    map = map_from(doc);
  } catch (const Error& e) {
    // Values the schema cannot express (e.g. colour syntax is checked there, mode enum too).
    throw Error(e.message(), {name});
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("unexpected value: ") + e.what(), {name});
  }
  map.path = file;
  for (size_t i = 0; i < map.levels.size(); ++i) {
    const std::string pointer = "/levels/" + std::to_string(i) + "/floor_plan";
    try {
      validate_map_server_params(map.levels[i].floor_plan.params, name);
    } catch (const Error& e) {
      throw Error(e.message(), {name, lines.line_of(pointer), 0, pointer});
    }
  }
  if (options.load_images) {
    for (size_t i = 0; i < map.levels.size(); ++i) {
      FloorPlan& fp = map.levels[i].floor_plan;
      const std::filesystem::path image = map.base_dir() / fp.image;
      const std::string pointer = "/levels/" + std::to_string(i) + "/floor_plan/image";
      try {
        fp.grid = load_occupancy_grid(image, fp.params);
      } catch (const Error& e) {
        throw Error(e.message() + " (" + image.string() + ")", {name, lines.line_of(pointer), 0, pointer});
      }
    }
  }
  return map;
}

SemanticMap load_semantic_map(const std::filesystem::path& path, const LoadOptions& options) {
  return parse_semantic_map(read_file(path), path, options);
}

void load_floor_plans(SemanticMap& map) {
  for (Level& level : map.levels) {
    level.floor_plan.grid =
        load_occupancy_grid(map.base_dir() / level.floor_plan.image, level.floor_plan.params);
  }
}

Json to_json(const SemanticMap& map) {
  Json doc = Json::object();
  doc["format"] = SemanticMap::kFormat;
  doc["version"] = SemanticMap::kVersion;
  if (!map.name.empty()) doc["name"] = map.name;
  if (!map.metadata.empty()) doc["metadata"] = sorted(map.metadata);
  Json classes = Json::array();
  for (const ObjectClass& c : map.classes) {
    Json cj = Json::object();
    cj["name"] = c.name;
    cj["color"] = to_hex(c.color);
    if (c.confidence_threshold) cj["confidence_threshold"] = canon(*c.confidence_threshold);
    cj["dynamic"] = c.dynamic;
    cj["lidar_obstacle"] = c.lidar_obstacle;
    classes.push_back(cj);
  }
  doc["classes"] = classes;
  doc["categories"] = map.categories;
  Json levels = Json::array();
  for (const Level& l : map.levels) levels.push_back(level_json(l));
  doc["levels"] = levels;
  return doc;
}

std::string to_canonical_text(const SemanticMap& map) { return dump_canonical(to_json(map)); }

void save_semantic_map(SemanticMap& map, const std::filesystem::path& path) {
  write_file_atomic(path, to_canonical_text(map));
  map.path = path;
}

}  // namespace floorcue
