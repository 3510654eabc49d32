#include "core/log/log_parse.hpp"

#include <algorithm>
#include <set>

#include <nlohmann/json.hpp>

#include "core/common/error.hpp"
#include "core/common/json_duplicates.hpp"
#include "core/common/json_text.hpp"

namespace floorcue {

namespace {

using Json = nlohmann::json;

// Where we are: file and line, plus the pointer of the value being read.
struct Place {
  const std::string& file;
  int line;

  [[noreturn]] void fail(const std::string& pointer, const std::string& message) const {
    throw Error(message, SourceLocation{file, line, 0, pointer});
  }
};

std::string child(const std::string& pointer, std::string_view key) {
  return pointer + "/" + std::string(key);
}
std::string child(const std::string& pointer, size_t index) { return pointer + "/" + std::to_string(index); }

const char* type_name(const Json& j) { return j.type_name(); }

const Json& required(const Json& obj, std::string_view key, const std::string& pointer, const Place& at) {
  const auto it = obj.find(key);
  if (it == obj.end()) at.fail(child(pointer, key), "missing required field \"" + std::string(key) + "\"");
  return *it;
}

double number(const Json& obj, std::string_view key, const std::string& pointer, const Place& at) {
  const Json& v = required(obj, key, pointer, at);
  if (!v.is_number()) {
    at.fail(child(pointer, key), "field \"" + std::string(key) + "\" must be a number, not " + type_name(v));
  }
  return v.get<double>();
}

int integer(const Json& obj, std::string_view key, const std::string& pointer, const Place& at) {
  const Json& v = required(obj, key, pointer, at);
  if (!v.is_number_integer()) {
    at.fail(child(pointer, key),
            "field \"" + std::string(key) + "\" must be an integer, not " + type_name(v));
  }
  // An unsigned value above INT64_MAX (2^64 - 1) would read as negative: compare it unsigned.
  const bool too_big = v.is_number_unsigned() && v.get<uint64_t>() > 100'000'000U;
  const auto value = too_big ? int64_t{0} : v.get<int64_t>();
  if (too_big || value < 0 || value > 100'000'000) {
    at.fail(child(pointer, key),
            "field \"" + std::string(key) + "\" is out of range 0..100000000: " + v.dump());
  }
  return static_cast<int>(value);
}

std::string string(const Json& obj, std::string_view key, const std::string& pointer, const Place& at) {
  const Json& v = required(obj, key, pointer, at);
  if (!v.is_string()) {
    at.fail(child(pointer, key), "field \"" + std::string(key) + "\" must be a string, not " + type_name(v));
  }
  return v.get<std::string>();
}

std::string optional_string(const Json& obj, std::string_view key, const std::string& pointer,
                            const Place& at) {
  const auto it = obj.find(key);
  if (it == obj.end() || it->is_null()) return {};
  if (!it->is_string()) at.fail(child(pointer, key), "field \"" + std::string(key) + "\" must be a string");
  return it->get<std::string>();
}

Pose2 pose(const Json& obj, std::string_view key, const std::string& pointer, const Place& at) {
  const Json& v = required(obj, key, pointer, at);
  const std::string p = child(pointer, key);
  if (!v.is_array() || v.size() != 3 ||
      !std::all_of(v.begin(), v.end(), [](const Json& e) { return e.is_number(); })) {
    at.fail(p, "field \"" + std::string(key) + "\" must be a pose [x, y, yaw] of 3 numbers");
  }
  return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
}

const Json& object_at(const Json& v, const std::string& pointer, const Place& at, const char* what) {
  if (!v.is_object()) at.fail(pointer, std::string(what) + " must be a JSON object, not " + type_name(v));
  return v;
}

Json parse_line_json(std::string_view line, const Place& at) {
  DuplicateKeyChecker<Json> duplicates;
  Json j = Json::parse(
      line.begin(), line.end(),
      [&duplicates](int depth, Json::parse_event_t event, Json& parsed) {
        return duplicates(depth, event, parsed);
      },
      /*allow_exceptions=*/false);
  if (j.is_discarded()) {
    // Re-parse with exceptions to learn where (only on the error path).
    try {
      const Json again = Json::parse(line.begin(), line.end());
      (void)again;
    } catch (const Json::exception& e) {
      throw json_syntax_error(e, line, at.file, at.line);
    }
    at.fail("", "invalid JSON");
  }
  if (duplicates.found()) {
    at.fail(find_duplicate_key(line).pointer,
            "duplicate key \"" + duplicates.key() + "\" (a key may appear only once in an object)");
  }
  return j;
}

LidarInfo parse_lidar(const Json& v, const std::string& p, const Place& at) {
  object_at(v, p, at, "a lidar");
  LidarInfo l;
  l.id = string(v, "id", p, at);
  l.pose = pose(v, "pose", p, at);
  l.angle_min_rad = number(v, "angle_min", p, at);
  l.angle_max_rad = number(v, "angle_max", p, at);
  l.count = integer(v, "count", p, at);
  if (l.count < 1) at.fail(child(p, "count"), "field \"count\" must be at least 1");
  l.range_min_m = number(v, "range_min", p, at);
  l.range_max_m = number(v, "range_max", p, at);
  if (!(l.range_max_m >= l.range_min_m)) {
    at.fail(child(p, "range_max"), "field \"range_max\" must not be below \"range_min\"");
  }
  return l;
}

CameraInfo parse_camera(const Json& v, const std::string& p, const Place& at) {
  object_at(v, p, at, "a camera");
  CameraInfo c;
  c.id = string(v, "id", p, at);
  c.width_px = integer(v, "width", p, at);
  c.height_px = integer(v, "height", p, at);
  c.fx_px = number(v, "fx", p, at);
  c.fy_px = number(v, "fy", p, at);
  if (!(c.fx_px > 0.0)) at.fail(child(p, "fx"), "field \"fx\" must be positive");
  if (!(c.fy_px > 0.0)) at.fail(child(p, "fy"), "field \"fy\" must be positive");
  c.cx_px = number(v, "cx", p, at);
  c.cy_px = number(v, "cy", p, at);
  c.pose = pose(v, "pose", p, at);
  return c;
}

template <typename T, typename ParseOne>
std::vector<T> parse_sensor_list(const Json& header, std::string_view key, const Place& at,
                                 ParseOne parse_one) {
  std::vector<T> out;
  const auto it = header.find(key);
  if (it == header.end() || it->is_null()) return out;
  const std::string p = child("", key);
  if (!it->is_array()) at.fail(p, "field \"" + std::string(key) + "\" must be an array");
  std::set<std::string> ids;
  for (size_t i = 0; i < it->size(); ++i) {
    out.push_back(parse_one((*it)[i], child(p, i), at));
    if (!ids.insert(out.back().id).second) {
      at.fail(child(child(p, i), "id"), "duplicate id \"" + out.back().id + "\"");
    }
  }
  return out;
}

ScanRecord parse_scan(const Json& j, const LogHeader& header, const Place& at) {
  ScanRecord r;
  const std::string id = string(j, "lidar", "", at);
  r.lidar = header.lidar_index(id);
  if (r.lidar < 0) at.fail("/lidar", "unknown lidar \"" + id + "\" (not in the header)");
  const Json& ranges = required(j, "ranges", "", at);
  const auto count = static_cast<size_t>(header.lidars[static_cast<size_t>(r.lidar)].count);
  if (!ranges.is_array() || ranges.size() != count) {
    at.fail("/ranges", "field \"ranges\" must be an array of " + std::to_string(count) +
                           " entries (lidar \"" + id + "\" count)" +
                           (ranges.is_array() ? ", not " + std::to_string(ranges.size()) : ""));
  }
  r.ranges_m.resize(count);
  for (size_t i = 0; i < count; ++i) {
    const Json& e = ranges[i];
    if (e.is_number()) {
      r.ranges_m[i] = e.get<double>();
    } else if (e.is_null()) {
      r.ranges_m[i] = std::numeric_limits<double>::quiet_NaN();
    } else {
      at.fail(child("/ranges", i), "a range must be a number or null, not " + std::string(type_name(e)));
    }
  }
  return r;
}

// The "bbox" of the object at `p`: [u_min, v_min, u_max, v_max], 4 numbers.
std::array<double, 4> bbox_of(const Json& bbox, const std::string& p, const Place& at) {
  if (!bbox.is_array() || bbox.size() != 4 ||
      !std::all_of(bbox.begin(), bbox.end(), [](const Json& e) { return e.is_number(); })) {
    at.fail(child(p, "bbox"), "field \"bbox\" must be [u_min, v_min, u_max, v_max] of 4 numbers");
  }
  return {bbox[0].get<double>(), bbox[1].get<double>(), bbox[2].get<double>(), bbox[3].get<double>()};
}

Detection parse_detection(const Json& v, const std::string& p, const Place& at) {
  object_at(v, p, at, "a detected object");
  Detection d;
  d.class_name = string(v, "class", p, at);
  d.confidence = number(v, "confidence", p, at);
  d.bbox_px = bbox_of(required(v, "bbox", p, at), p, at);
  return d;
}

// The header index of the record's "camera".
int camera_of(const Json& j, const LogHeader& header, const Place& at) {
  const std::string id = string(j, "camera", "", at);
  const int camera = header.camera_index(id);
  if (camera < 0) at.fail("/camera", "unknown camera \"" + id + "\" (not in the header)");
  return camera;
}

DetectionsRecord parse_detections(const Json& j, const LogHeader& header, const Place& at) {
  DetectionsRecord r;
  r.camera = camera_of(j, header, at);
  const Json& objects = required(j, "objects", "", at);
  if (!objects.is_array()) at.fail("/objects", "field \"objects\" must be an array");
  r.objects.reserve(objects.size());
  for (size_t i = 0; i < objects.size(); ++i)
    r.objects.push_back(parse_detection(objects[i], child("/objects", i), at));
  return r;
}

TextRead parse_text_read(const Json& v, const std::string& p, const Place& at) {
  object_at(v, p, at, "a text read");
  TextRead r;
  r.text = string(v, "text", p, at);
  r.confidence = number(v, "confidence", p, at);
  if (const auto bbox = v.find("bbox"); bbox != v.end()) r.bbox_px = bbox_of(*bbox, p, at);
  if (const auto bearing = v.find("bearing"); bearing != v.end()) {
    if (!bearing->is_number()) at.fail(child(p, "bearing"), "field \"bearing\" must be a number (radians)");
    r.bearing_rad = bearing->get<double>();
  }
  return r;
}

TextRecord parse_text(const Json& j, const LogHeader& header, const Place& at) {
  TextRecord r;
  r.camera = camera_of(j, header, at);
  const Json& reads = required(j, "reads", "", at);
  if (!reads.is_array()) at.fail("/reads", "field \"reads\" must be an array");
  r.reads.reserve(reads.size());
  for (size_t i = 0; i < reads.size(); ++i) r.reads.push_back(parse_text_read(reads[i], child("/reads", i), at));
  return r;
}

}  // namespace

bool is_blank_line(std::string_view line) {
  return std::all_of(line.begin(), line.end(),
                     [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; });
}

LogHeader parse_log_header(std::string_view line, const std::string& file, int line_number) {
  const Place at{file, line_number};
  const Json j = parse_line_json(line, at);
  object_at(j, "", at, "the header");
  const std::string type = string(j, "type", "", at);
  if (type != "header")
    at.fail("/type", "line 1 must be the header (type \"header\"), not type \"" + type + "\"");
  const std::string format = string(j, "format", "", at);
  if (format != kLogFormat)
    at.fail("/format", "field \"format\" must be \"floorcue-log\", not \"" + format + "\"");
  LogHeader h;
  h.version = integer(j, "version", "", at);
  if (h.version != kLogVersion) {
    at.fail("/version", "log version " + std::to_string(h.version) +
                            " is not supported (this reader reads version " + std::to_string(kLogVersion) +
                            ")");
  }
  h.robot = optional_string(j, "robot", "", at);
  h.notes = optional_string(j, "notes", "", at);
  h.lidars = parse_sensor_list<LidarInfo>(j, "lidars", at, parse_lidar);
  h.cameras = parse_sensor_list<CameraInfo>(j, "cameras", at, parse_camera);
  return h;
}

ParsedLine parse_log_record(std::string_view line, const LogHeader& header, const std::string& file,
                            int line_number) {
  ParsedLine out;
  if (is_blank_line(line)) return out;
  const Place at{file, line_number};
  const Json j = parse_line_json(line, at);
  object_at(j, "", at, "a record");
  const std::string type = string(j, "type", "", at);
  const bool known =
      type == "odom" || type == "scan" || type == "detections" || type == "ground_truth" || type == "text";
  if (!known) {
    if (type == "header") at.fail("/type", "a second header (the header is line 1 only)");
    const auto t = j.find("t");  // unknown record types are ignored but still keep time order
    if (t != j.end() && t->is_number()) out.t_s = t->get<double>();
    return out;
  }
  const double t_s = number(j, "t", "", at);
  out.t_s = t_s;
  if (type == "odom") {
    out.record = OdomRecord{t_s, pose(j, "pose", "", at)};
  } else if (type == "ground_truth") {
    out.record = GroundTruthRecord{t_s, pose(j, "pose", "", at)};
  } else if (type == "scan") {
    ScanRecord r = parse_scan(j, header, at);
    r.t_s = t_s;
    out.record = std::move(r);
  } else if (type == "text") {
    TextRecord r = parse_text(j, header, at);
    r.t_s = t_s;
    out.record = std::move(r);
  } else {
    DetectionsRecord r = parse_detections(j, header, at);
    r.t_s = t_s;
    out.record = std::move(r);
  }
  return out;
}

}  // namespace floorcue
