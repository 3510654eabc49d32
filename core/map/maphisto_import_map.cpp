// MAPhisto import, part 2: the reader, the `map` block against the YAML next to it, and
// roomseg.png. The rooms and objects are read in maphisto_import.cpp.
#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <utility>
#include <vector>

#include "core/common/text.hpp"
#include "core/map/image_file.hpp"
#include "core/map/map_server.hpp"
#include "core/map/maphisto.hpp"
#include "core/map/maphisto_reader.hpp"
#include "core/map/region_raster.hpp"

namespace floorcue::maphisto_detail {

namespace fs = std::filesystem;

ConfigReader::ConfigReader(fs::path config, std::string_view text, Diagnostics& warnings)
    : config_(std::move(config)), file_(config_.string()), lines_(text), warnings_(&warnings) {}

SourceLocation ConfigReader::at(const std::string& pointer) const {
  return {file_, lines_.line_of(pointer), 0, pointer};
}

void ConfigReader::warn(const std::string& pointer, std::string message, std::optional<int> room_id,
                        std::optional<int> object_id) {
  Diagnostic d;
  d.rule = kMaphistoRule;
  d.severity = Severity::kWarning;
  d.message = std::move(message);
  d.where = at(pointer);
  d.level = 0;
  d.room_id = room_id;
  d.object_id = object_id;
  warnings_->push_back(std::move(d));
}

void ConfigReader::fail(const std::string& pointer, const std::string& message) const {
  throw Error(message, at(pointer));
}

const Json* ConfigReader::member(const Json& obj, const std::string& pointer, const char* key) const {
  if (!obj.is_object()) fail(pointer, std::string("expected an object with '") + key + "'");
  const auto it = obj.find(key);
  return it == obj.end() ? nullptr : &*it;
}

const Json& ConfigReader::require(const Json& obj, const std::string& pointer, const char* key) const {
  const Json* v = member(obj, pointer, key);
  if (v == nullptr) fail(pointer, std::string("missing required key '") + key + "'");
  return *v;
}

int ConfigReader::integer(const Json& value, const std::string& pointer, const char* what) const {
  if (value.is_number_integer()) {
    const auto v = value.get<int64_t>();
    if (v >= INT32_MIN && v <= INT32_MAX) return static_cast<int>(v);
  } else if (value.is_number_float()) {
    const double v = value.get<double>();
    if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 2e9) return static_cast<int>(v);
  }
  fail(pointer, std::string("expected an integer (") + what + "), got " + value.dump());
}

double ConfigReader::number(const Json& value, const std::string& pointer, const char* what) const {
  if (!value.is_number()) fail(pointer, std::string("expected a number (") + what + "), got " + value.dump());
  return value.get<double>();
}

std::string ConfigReader::string(const Json& value, const std::string& pointer, const char* what) const {
  if (!value.is_string()) fail(pointer, std::string("expected a string (") + what + "), got " + value.dump());
  return value.get<std::string>();
}

const Json& ConfigReader::array(const Json& value, const std::string& pointer, const char* what) const {
  if (!value.is_array())
    fail(pointer, std::string("expected an array (") + what + "), got " + value.type_name());
  return value;
}

namespace {

// Which map_server keys the block sets (the rest come from the YAML or map_server's defaults).
struct MapBlock {
  MapServerParams params;
  bool has_image = false, has_resolution = false, has_origin = false, has_negate = false;
  bool has_occupied = false, has_free = false, has_mode = false;
  std::string pointer = "/map";
};

bool read_negate(ConfigReader& r, const Json& v, const std::string& p) {
  if (v.is_boolean()) return v.get<bool>();
  const int n = r.integer(v, p, "negate: 0 or 1");
  if (n != 0 && n != 1) r.fail(p, "negate must be 0 or 1, got " + std::to_string(n));
  return n == 1;
}

void read_origin(ConfigReader& r, const Json& v, const std::string& p, MapServerParams& params) {
  r.array(v, p, "origin [x, y, yaw]");
  if (v.size() != 3) r.fail(p, "origin must have 3 numbers [x, y, yaw], got " + std::to_string(v.size()));
  params.origin_x_m = r.number(v[0], p + "/0", "origin x in metres");
  params.origin_y_m = r.number(v[1], p + "/1", "origin y in metres");
  params.origin_yaw_rad = r.number(v[2], p + "/2", "origin yaw in radians");
}

MapBlock read_map_block(ConfigReader& r, const Json& doc) {
  MapBlock b;
  const Json* map = r.member(doc, "", "map");
  if (map == nullptr) return b;
  if (map->is_array() && map->size() == 1) {
    // One version of Maphisto's CreateMapAssets writes the block as a one-element list.
    r.warn("/map", "the map block is a one-element list; hsmcl reads an object (config[\"map\"][\"type\"])");
    map = &(*map)[0];
    b.pointer = "/map/0";
  }
  const std::string& p = b.pointer;
  if (!map->is_object()) r.fail(p, "expected the map block to be an object (map_server YAML plus type)");
  if (const Json* t = r.member(*map, p, "type"); t == nullptr || *t != "GMap") {
    r.warn(p + "/type", "map type is " + (t == nullptr ? std::string("missing") : t->dump()) +
                            "; hsmcl loads the floor plan only for type \"GMap\"");
  }
  if (const Json* v = r.member(*map, p, "image")) {
    b.params.image = r.string(*v, p + "/image", "floor plan image file name");
    b.has_image = true;
  }
  if (const Json* v = r.member(*map, p, "resolution")) {
    b.params.resolution_m_per_px = r.number(*v, p + "/resolution", "metres per pixel");
    b.has_resolution = true;
  }
  if (const Json* v = r.member(*map, p, "origin")) {
    read_origin(r, *v, p + "/origin", b.params);
    b.has_origin = true;
  }
  if (const Json* v = r.member(*map, p, "negate")) {
    b.params.negate = read_negate(r, *v, p + "/negate");
    b.has_negate = true;
  }
  if (const Json* v = r.member(*map, p, "occupied_thresh")) {
    b.params.occupied_thresh = r.number(*v, p + "/occupied_thresh", "occupied threshold in [0, 1]");
    b.has_occupied = true;
  }
  if (const Json* v = r.member(*map, p, "free_thresh")) {
    b.params.free_thresh = r.number(*v, p + "/free_thresh", "free threshold in [0, 1]");
    b.has_free = true;
  }
  if (const Json* v = r.member(*map, p, "mode")) {
    try {
      b.params.mode = map_mode_from_string(r.string(*v, p + "/mode", "trinary, scale or raw"));
    } catch (const Error& e) {
      r.fail(p + "/mode", e.message());
    }
    b.has_mode = true;
  }
  return b;
}

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

// The map_server YAML files in the folder that describe `image` (all YAMLs when image is "").
std::vector<std::pair<fs::path, MapServerParams>> yamls_next_to(const fs::path& folder,
                                                                const std::string& image) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file(ec) && (ext == ".yaml" || ext == ".yml")) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  std::vector<std::pair<fs::path, MapServerParams>> out;
  for (const fs::path& f : files) {
    try {
      MapServerParams p = load_map_server_yaml(f);
      if (image.empty() || same_file(folder / p.image, folder / image)) out.emplace_back(f, p);
    } catch (const Error&) {
      // Not a map_server YAML (or a broken one that floor.config does not rely on).
    }
  }
  return out;
}

bool nearly_equal(double a, double b) {
  return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a) + std::abs(b));
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// Fills the keys the block lacks from the YAML and reports every key on which they disagree.
// The block wins: it is what hsmcl's localizer reads.
void reconcile(ConfigReader& r, MapBlock& b, const fs::path& yaml, const MapServerParams& y) {
  const std::string name = yaml.filename().string();
  const auto check = [&](bool has, const char* key, const std::string& block_value,
                         const std::string& yaml_value, bool equal) {
    if (!has || equal) return;
    r.warn(b.pointer + "/" + key, std::string("map block says ") + key + " " + block_value + " but " + name +
                                      " says " + yaml_value + "; using the map block (what hsmcl reads)");
  };
  MapServerParams& p = b.params;
  check(b.has_resolution, "resolution", num(p.resolution_m_per_px), num(y.resolution_m_per_px),
        nearly_equal(p.resolution_m_per_px, y.resolution_m_per_px));
  check(b.has_origin, "origin",
        "[" + num(p.origin_x_m) + ", " + num(p.origin_y_m) + ", " + num(p.origin_yaw_rad) + "]",
        "[" + num(y.origin_x_m) + ", " + num(y.origin_y_m) + ", " + num(y.origin_yaw_rad) + "]",
        nearly_equal(p.origin_x_m, y.origin_x_m) && nearly_equal(p.origin_y_m, y.origin_y_m) &&
            nearly_equal(p.origin_yaw_rad, y.origin_yaw_rad));
  check(b.has_negate, "negate", p.negate ? "1" : "0", y.negate ? "1" : "0", p.negate == y.negate);
  check(b.has_occupied, "occupied_thresh", num(p.occupied_thresh), num(y.occupied_thresh),
        nearly_equal(p.occupied_thresh, y.occupied_thresh));
  check(b.has_free, "free_thresh", num(p.free_thresh), num(y.free_thresh),
        nearly_equal(p.free_thresh, y.free_thresh));
  check(b.has_mode, "mode", to_string(p.mode), to_string(y.mode), p.mode == y.mode);
  // Keys missing from the block: the YAML is the map_server file the block was copied from.
  for (auto [has, key] : {std::pair{b.has_image, "image"}, std::pair{b.has_resolution, "resolution"},
                          std::pair{b.has_origin, "origin"}}) {
    if (!has) r.warn(b.pointer, std::string("map block has no ") + key + "; taken from " + name);
  }
  if (!b.has_image) p.image = y.image;
  if (!b.has_resolution) p.resolution_m_per_px = y.resolution_m_per_px;
  if (!b.has_origin) {
    p.origin_x_m = y.origin_x_m;
    p.origin_y_m = y.origin_y_m;
    p.origin_yaw_rad = y.origin_yaw_rad;
  }
  if (!b.has_negate) p.negate = y.negate;
  if (!b.has_occupied) p.occupied_thresh = y.occupied_thresh;
  if (!b.has_free) p.free_thresh = y.free_thresh;
  if (!b.has_mode) p.mode = y.mode;
  b.has_image = b.has_resolution = b.has_origin = true;
}

}  // namespace

FloorPlan read_floor_plan(ConfigReader& r, const Json& doc) {
  MapBlock b = read_map_block(r, doc);
  const auto yamls = yamls_next_to(r.folder(), b.has_image ? b.params.image : "");
  if (!yamls.empty()) {
    for (const auto& [file, params] : yamls) reconcile(r, b, file, params);
  } else if (!b.has_image || !b.has_resolution || !b.has_origin) {
    r.fail(b.pointer,
           "the map block needs image, resolution and origin (no map_server YAML next to it has them)");
  }
  try {
    validate_map_server_params(b.params, r.config().string());
  } catch (const Error& e) {
    r.fail(b.pointer, e.message());
  }
  FloorPlan fp;
  fp.params = b.params;
  const fs::path image = fs::absolute(r.folder() / b.params.image);
  fp.image = image.lexically_normal().string();
  try {
    fp.grid = load_occupancy_grid(image, fp.params);
  } catch (const Error& e) {
    r.fail(b.pointer + "/image", e.message() + " (" + image.string() + ")");
  }
  return fp;
}

cv::Mat read_room_labels(ConfigReader& r, const Json& doc, const OccupancyGrid& grid) {
  std::string name;
  if (const Json* v = r.member(doc, "", "roomSeg")) {
    name = r.string(*v, "/roomSeg", "room segmentation image file name");
  } else if (fs::exists(r.folder() / kMaphistoRoomSegName)) {
    r.warn("", std::string("no roomSeg key; using ") + kMaphistoRoomSegName + " from the folder");
    name = kMaphistoRoomSegName;
  } else {
    r.warn("", "no roomSeg key and no roomseg.png: rooms have no regions");
    return {};
  }
  const fs::path file = r.folder() / name;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    r.fail("/roomSeg", "room segmentation image not found: " + file.string());
  cv::Mat img;
  try {
    img = read_image_file(file, cv::IMREAD_UNCHANGED);
  } catch (const Error& e) {
    // Say why when it is not simply undecodable (an image beyond OpenCV's size limit).
    r.fail("/roomSeg", e.message().starts_with("cannot decode")
                           ? "cannot decode the room segmentation image " + file.string()
                           : "the room segmentation image " + file.string() + ": " + e.message());
  }
  if (img.depth() != CV_8U)
    r.fail("/roomSeg", "the room segmentation must be an 8-bit image: " + file.string());
  if (img.cols != grid.width_px() || img.rows != grid.height_px()) {
    r.fail("/roomSeg", name + " is " + std::to_string(img.cols) + " x " + std::to_string(img.rows) +
                           " px but the floor plan is " + std::to_string(grid.width_px()) + " x " +
                           std::to_string(grid.height_px()) + " px");
  }
  if (img.channels() >= 3) {
    // hsmcl reads the room index from the red channel (split[2] of the BGR image).
    std::vector<cv::Mat> ch;
    cv::split(img, ch);
    if (cv::countNonZero(ch[0] != ch[2]) + cv::countNonZero(ch[1] != ch[2]) > 0) {
      r.warn("/roomSeg",
             name + " is a colour image whose channels differ; reading the red channel, as hsmcl does");
    }
    img = ch[2];
  }
  cv::Mat labels;
  img.convertTo(labels, CV_32S);
  return labels;
}

void assign_room_regions(ConfigReader& r, const cv::Mat& labels, const OccupancyGrid& grid,
                         std::vector<Room>& rooms) {
  std::vector<bool> seen(rooms.size(), false);
  for (const LabelPolygon& lp : polygons_from_labels(labels, grid)) {
    const auto index = static_cast<size_t>(lp.label - 1);
    if (index >= rooms.size()) {
      r.warn("/roomSeg", std::to_string(lp.pixel_count) + " pixels of roomseg have value " +
                             std::to_string(lp.label) + " but there is no room " +
                             std::to_string(lp.label - 1) + " (rooms has " + std::to_string(rooms.size()) +
                             " entries); they are left outside every room");
      continue;
    }
    seen[index] = true;
    Room& room = rooms[index];
    room.region = lp.polygon;
    if (lp.piece_count > 1 || lp.hole_count > 0) {
      r.warn("/rooms/" + std::to_string(index),
             "the roomseg region of this room (value " + std::to_string(lp.label) + ") has " +
                 plural(lp.piece_count, "piece") + " and " + plural(lp.hole_count, "hole") +
                 "; its region is the outline of the largest piece (" + std::to_string(lp.dropped_pixels) +
                 " pixels of other pieces dropped, " + std::to_string(lp.hole_pixels) +
                 " hole pixels filled)",
             room.id);
    }
  }
  for (size_t i = 0; i < rooms.size(); ++i) {
    if (seen[i]) continue;
    r.warn("/rooms/" + std::to_string(i),
           "roomseg has no pixels with value " + std::to_string(i + 1) + ": this room has no region",
           rooms[i].id);
  }
}

}  // namespace floorcue::maphisto_detail
