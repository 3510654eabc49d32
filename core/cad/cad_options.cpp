#include "core/cad/cad_options.hpp"

#include "core/common/error.hpp"
#include "core/common/json_text.hpp"

namespace floorcue {

namespace {

constexpr const char* kOptionsPointer = "/metadata/cad_source/options";

template <typename T>
void read_into(const nlohmann::ordered_json& j, const char* key, T& out, const std::string& file) {
  if (!j.contains(key)) return;
  try {
    out = j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw Error(std::string("unexpected value for import option '") + key + "': " + j.at(key).dump(),
                {file, 0, 0, json_pointer_append(kOptionsPointer, key)});
  }
}

}  // namespace

nlohmann::ordered_json to_json(const CadImportOptions& o) {
  nlohmann::ordered_json j;
  j["resolution"] = o.resolution_m_per_px;
  j["units"] = to_string(o.units);
  j["wall_layers"] = o.layers.walls;
  j["door_layers"] = o.layers.doors;
  j["label_layers"] = o.layers.labels;
  j["ignored_layers"] = o.layers.ignored;
  j["guess_layers"] = o.guess_layers;
  j["door_blocks"] = o.door_blocks;
  nlohmann::ordered_json classes = nlohmann::ordered_json::object();
  for (const BlockClassRule& r : o.block_classes) classes[r.pattern] = r.class_name;
  j["block_classes"] = classes;
  j["margin_m"] = o.margin_m;
  j["cavity_max_width_m"] = o.cavity_max_width_m;
  j["door_width_m"] = o.rooms.door_width_m;
  j["min_room_area_m2"] = o.rooms.min_room_area_m2;
  j["simplify_tolerance_m"] = o.rooms.simplify_tolerance_m;
  return j;
}

CadImportOptions cad_options_from_json(const nlohmann::ordered_json& j, CadImportOptions base,
                                       const std::string& file) {
  if (!j.is_object())
    throw Error("the recorded import options are not an object", {file, 0, 0, kOptionsPointer});
  read_into(j, "resolution", base.resolution_m_per_px, file);
  std::string units = to_string(base.units);
  read_into(j, "units", units, file);
  base.units = cad_units_from_string(units);
  read_into(j, "wall_layers", base.layers.walls, file);
  read_into(j, "door_layers", base.layers.doors, file);
  read_into(j, "label_layers", base.layers.labels, file);
  read_into(j, "ignored_layers", base.layers.ignored, file);
  read_into(j, "guess_layers", base.guess_layers, file);
  read_into(j, "door_blocks", base.door_blocks, file);
  if (j.contains("block_classes")) {
    const auto& classes = j.at("block_classes");
    if (!classes.is_object()) {
      throw Error("block_classes must be an object",
                  {file, 0, 0, json_pointer_append(kOptionsPointer, "block_classes")});
    }
    base.block_classes = parse_block_classes(classes.dump(), file);
  }
  read_into(j, "margin_m", base.margin_m, file);
  read_into(j, "cavity_max_width_m", base.cavity_max_width_m, file);
  read_into(j, "door_width_m", base.rooms.door_width_m, file);
  read_into(j, "min_room_area_m2", base.rooms.min_room_area_m2, file);
  read_into(j, "simplify_tolerance_m", base.rooms.simplify_tolerance_m, file);
  return base;
}

}  // namespace floorcue
