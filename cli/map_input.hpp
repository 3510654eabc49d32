#pragma once

#include <ostream>
#include <string>

#include "core/common/diagnostic.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue::cli {

// A map named on the command line: a native NAME.floorcue.json, or a MAPhisto/hsmcl folder
// (or its floor.config), which is imported on the fly.
struct LoadedMap {
  SemanticMap map;
  Diagnostics import_warnings;  // empty for native maps
  bool imported = false;
};

[[nodiscard]] LoadedMap load_map_input(const std::string& path, bool load_images = true);
void print_import_warnings(const LoadedMap& loaded, std::ostream& out);

// A map to localize in: native, MAPhisto folder, or a plain map_server YAML (one level, no
// rooms or objects). Import warnings go to stderr.
[[nodiscard]] SemanticMap load_localization_map(const std::string& path);

// The index of the level with id `level` (--level); "" = the first. Error when absent.
[[nodiscard]] size_t level_index(const SemanticMap& map, const std::string& level);

}  // namespace floorcue::cli
