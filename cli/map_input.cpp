#include "cli/map_input.hpp"

#include <filesystem>
#include <iostream>

#include "core/common/error.hpp"
#include "core/localization/localization_map.hpp"
#include "core/map/maphisto.hpp"
#include "core/map/native_format.hpp"

namespace floorcue::cli {

LoadedMap load_map_input(const std::string& path, bool load_images) {
  LoadedMap out;
  if (is_maphisto_path(path)) {
    // The importer needs the floor plan's size to place pixel rectangles, so it always loads it.
    MaphistoImport imported = import_maphisto(path);
    out.map = std::move(imported.map);
    out.import_warnings = std::move(imported.warnings);
    out.imported = true;
    std::error_code ec;
    const bool folder = std::filesystem::is_directory(path, ec);
    out.map.path = folder ? std::filesystem::path(path) / kMaphistoConfigName : std::filesystem::path(path);
    return out;
  }
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw Error(std::string("a folder without ") + kMaphistoConfigName +
                    ": expected a map (NAME.floorcue.json) or a MAPhisto folder",
                {path});
  }
  out.map = load_semantic_map(path, {.load_images = load_images});
  return out;
}

void refuse_to_overwrite_floor_plan(const std::filesystem::path& out, const std::filesystem::path& floor_plan,
                                    const std::string& what) {
  std::error_code ec;
  const auto a = std::filesystem::weakly_canonical(std::filesystem::absolute(out), ec);
  const auto b = std::filesystem::weakly_canonical(std::filesystem::absolute(floor_plan), ec);
  if (!ec && a == b) {
    throw Error("is the map's floor plan image (" + floor_plan.string() + "); " + what +
                    " would replace its walls with a picture: choose another file",
                {out.string()});
  }
}

void refuse_to_overwrite_floor_plans(const std::filesystem::path& out, const SemanticMap& map,
                                     const std::string& what) {
  for (const Level& level : map.levels) {
    if (!level.floor_plan.image.empty())
      refuse_to_overwrite_floor_plan(out, map.base_dir() / level.floor_plan.image, what);
  }
}

void print_import_warnings(const LoadedMap& loaded, std::ostream& out) {
  for (const Diagnostic& d : loaded.import_warnings) {
    const std::string where = d.where.to_string();
    out << to_string(d.severity) << ": " << (where.empty() ? "" : where + ": ") << d.message << "\n";
  }
}

SemanticMap load_localization_map(const std::string& path) {
  const std::filesystem::path p(path);
  if (p.extension() == ".yaml" || p.extension() == ".yml") return semantic_map_from_map_server(p);
  LoadedMap loaded = load_map_input(path);
  print_import_warnings(loaded, std::cerr);
  return std::move(loaded.map);
}

size_t level_index(const SemanticMap& map, const std::string& level) {
  if (level.empty()) return 0;
  for (size_t i = 0; i < map.levels.size(); ++i) {
    if (map.levels[i].id == level) return i;
  }
  throw Error("the map has no level \"" + level + "\"");
}

void write_edited_map(SemanticMap& map, const std::string& out, bool in_place) {
  if (in_place) {
    save_semantic_map(map, map.path);
    std::cout << map.path.string() << ": rewritten\n";
  } else if (!out.empty()) {
    rebase_floor_plan_images(map, out);
    save_semantic_map(map, out);
    std::cout << out << ": written\n";
  } else {
    std::cout << "(nothing written: use -o OUT.floorcue.json or --in-place)\n";
  }
}

void rebase_floor_plan_images(SemanticMap& map, const std::filesystem::path& out_file) {
  const std::filesystem::path out_dir = std::filesystem::absolute(out_file).parent_path();
  for (Level& level : map.levels) {
    const std::filesystem::path image = std::filesystem::absolute(map.base_dir() / level.floor_plan.image);
    level.floor_plan.image = std::filesystem::relative(image, out_dir).generic_string();
  }
}

}  // namespace floorcue::cli
