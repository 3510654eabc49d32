#include "core/cad/cad_flags.hpp"

namespace floorcue {

namespace {

void apply(const std::string& text, std::vector<std::string>& patterns) {
  if (text.empty()) return;
  patterns = text == "-" ? std::vector<std::string>{} : split_patterns(text);
}

}  // namespace

CadImportOptions import_options_from_flags(const CadOptionFlags& f, CadImportOptions base) {
  if (f.resolution_m_per_px) base.resolution_m_per_px = *f.resolution_m_per_px;
  if (!f.units.empty()) base.units = cad_units_from_string(f.units);
  // A layer flag says which layers hold what: the roles are no longer guessed (cad_layers.hpp).
  if (!f.wall_layers.empty() || !f.door_layers.empty() || !f.label_layers.empty()) base.guess_layers = false;
  apply(f.wall_layers, base.layers.walls);
  apply(f.door_layers, base.layers.doors);
  apply(f.label_layers, base.layers.labels);
  apply(f.ignored_layers, base.layers.ignored);
  apply(f.door_blocks, base.door_blocks);
  if (!f.block_classes_file.empty()) base.block_classes = load_block_classes(f.block_classes_file);
  return base;
}

std::string default_floor_plan_image(const std::filesystem::path& map_path) {
  std::string name = map_path.filename().string();
  for (const char* suffix : {".floorcue.json", ".json"}) {
    const std::string s = suffix;
    if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0) {
      name.resize(name.size() - s.size());
      break;
    }
  }
  return name + ".png";
}

}  // namespace floorcue
