#include "core/cad/cad_source.hpp"

#include <system_error>

#include "core/cad/cad_reader.hpp"
#include "core/cad/sha256.hpp"
#include "core/common/error.hpp"
#include "core/common/json_text.hpp"
#include "core/map/native_format.hpp"

namespace floorcue {

namespace {

constexpr const char* kSourcePointer = "/metadata/cad_source";

const nlohmann::ordered_json& member(const nlohmann::ordered_json& j, const char* key, const std::string& where,
                                     const std::string& file) {
  if (!j.is_object() || !j.contains(key)) {
    throw Error(std::string("the drawing record lacks '") + key + "'", {file, 0, 0, where});
  }
  return j.at(key);
}

template <typename T>
T get(const nlohmann::ordered_json& j, const char* key, const std::string& where, const std::string& file) {
  const auto& v = member(j, key, where, file);
  try {
    return v.get<T>();
  } catch (const nlohmann::json::exception&) {
    throw Error(std::string("unexpected value for '") + key + "': " + v.dump(),
                {file, 0, 0, json_pointer_append(where, key)});
  }
}

std::filesystem::path absolute_normal(const std::filesystem::path& p) {
  std::error_code ec;
  const std::filesystem::path a = std::filesystem::absolute(p, ec);
  return (ec ? p : a).lexically_normal();
}

std::string recorded_path(const std::filesystem::path& drawing, const std::filesystem::path& map_path) {
  const std::filesystem::path file = absolute_normal(drawing);
  if (map_path.empty()) return file.generic_string();
  const std::filesystem::path dir = absolute_normal(map_path).parent_path();
  const std::filesystem::path rel = file.lexically_relative(dir);
  return rel.empty() ? file.generic_string() : rel.generic_string();
}

}  // namespace

nlohmann::ordered_json to_json(const CadSourceRecord& r) {
  nlohmann::ordered_json j;
  j["path"] = r.path;
  j["sha256"] = r.sha256;
  j["size_bytes"] = r.size_bytes;
  j["format"] = r.format;
  j["level"] = r.level;
  j["units"] = r.units;
  j["metres_per_unit"] = r.metres_per_unit;
  j["options"] = r.options;
  j["rooms"] = nlohmann::ordered_json::array();
  for (const CadImportedRoom& room : r.rooms) {
    nlohmann::ordered_json e{{"id", room.id}, {"name", room.name}};
    if (room.area_m2) {
      e["area_m2"] = round_to(*room.area_m2, kCanonicalDecimals);
      e["area_label"] = room.area_text;
    }
    j["rooms"].push_back(e);
  }
  j["objects"] = nlohmann::ordered_json::array();
  for (const CadImportedObject& o : r.objects) {
    const auto d = [](double v) { return round_to(v, kCanonicalDecimals); };
    j["objects"].push_back({{"id", o.id},
                            {"source", o.source},
                            {"class", o.class_name},
                            {"rect", {d(o.rect.x_min_m), d(o.rect.y_min_m), d(o.rect.x_max_m), d(o.rect.y_max_m)}}});
  }
  return j;
}

CadSourceRecord cad_source_from_json(const nlohmann::ordered_json& j, const std::string& file) {
  const std::string p = kSourcePointer;
  if (!j.is_object()) throw Error("the drawing record is not an object", {file, 0, 0, p});
  CadSourceRecord r;
  r.path = get<std::string>(j, "path", p, file);
  r.sha256 = get<std::string>(j, "sha256", p, file);
  r.size_bytes = j.contains("size_bytes") ? get<uint64_t>(j, "size_bytes", p, file) : 0;
  r.format = j.contains("format") ? get<std::string>(j, "format", p, file) : "";
  r.level = j.contains("level") ? get<std::string>(j, "level", p, file) : "";
  r.units = j.contains("units") ? get<std::string>(j, "units", p, file) : "";
  r.metres_per_unit = j.contains("metres_per_unit") ? get<double>(j, "metres_per_unit", p, file) : 1.0;
  if (j.contains("options")) r.options = j.at("options");
  if (j.contains("rooms")) {
    const auto& rooms = member(j, "rooms", p, file);
    for (size_t i = 0; i < rooms.size(); ++i) {
      const std::string at = json_pointer_append(json_pointer_append(p, "rooms"), i);
      CadImportedRoom room{get<int>(rooms[i], "id", at, file), get<std::string>(rooms[i], "name", at, file)};
      if (rooms[i].contains("area_m2")) room.area_m2 = get<double>(rooms[i], "area_m2", at, file);
      if (rooms[i].contains("area_label")) room.area_text = get<std::string>(rooms[i], "area_label", at, file);
      r.rooms.push_back(room);
    }
  }
  if (j.contains("objects")) {
    const auto& objects = member(j, "objects", p, file);
    for (size_t i = 0; i < objects.size(); ++i) {
      const std::string at = json_pointer_append(json_pointer_append(p, "objects"), i);
      const auto rect = get<std::vector<double>>(objects[i], "rect", at, file);
      if (rect.size() != 4) throw Error("expected [x0, y0, x1, y1]", {file, 0, 0, json_pointer_append(at, "rect")});
      r.objects.push_back({get<int>(objects[i], "id", at, file), get<std::string>(objects[i], "source", at, file),
                           get<std::string>(objects[i], "class", at, file), {rect[0], rect[1], rect[2], rect[3]}});
    }
  }
  return r;
}

std::optional<CadSourceRecord> read_cad_source(const SemanticMap& map) {
  if (!map.metadata.is_object() || !map.metadata.contains(kCadSourceKey)) return std::nullopt;
  return cad_source_from_json(map.metadata.at(kCadSourceKey), map.path.string());
}

void write_cad_source(SemanticMap& map, const CadSourceRecord& record) {
  if (!map.metadata.is_object()) map.metadata = nlohmann::ordered_json::object();
  map.metadata[kCadSourceKey] = to_json(record);
}

void describe_drawing_file(CadSourceRecord& record, const std::filesystem::path& drawing,
                           const std::filesystem::path& map_path) {
  record.path = recorded_path(drawing, map_path);
  record.sha256 = sha256_file(drawing);
  std::error_code ec;
  const auto size = std::filesystem::file_size(drawing, ec);
  record.size_bytes = ec ? 0 : static_cast<uint64_t>(size);
  record.format = cad_format_for(drawing);
}

std::filesystem::path cad_source_file(const SemanticMap& map, const CadSourceRecord& record) {
  const std::filesystem::path p(record.path);
  return p.is_absolute() ? p : (map.base_dir() / p).lexically_normal();
}

void rebase_cad_source(SemanticMap& map, const std::filesystem::path& new_map_path) {
  std::optional<CadSourceRecord> record = read_cad_source(map);
  if (!record) return;
  record->path = recorded_path(cad_source_file(map, *record), new_map_path);
  write_cad_source(map, *record);
}

std::optional<CadSourceChange> cad_source_changed(const SemanticMap& map) {
  const std::optional<CadSourceRecord> record = read_cad_source(map);
  if (!record) return std::nullopt;
  CadSourceChange change;
  change.drawing = cad_source_file(map, *record);
  change.recorded_sha256 = record->sha256;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(change.drawing, ec)) {
    change.state = CadSourceChange::State::kMissing;
    change.message = "the drawing this map was imported from is missing: " + record->path;
    return change;
  }
  change.current_sha256 = sha256_file(change.drawing);
  if (change.current_sha256 != change.recorded_sha256) {
    change.state = CadSourceChange::State::kChanged;
    change.message = "the drawing " + record->path +
                     " changed since it was imported; `floorcue cad reimport` updates the map and keeps its "
                     "edits";
  }
  return change;
}

}  // namespace floorcue
