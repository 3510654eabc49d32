#pragma once

#include <filesystem>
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

// Error naming `out` when it is the same file as `floor_plan`: a picture written there would
// replace the walls of the map (`what` names the option, e.g. "--preview").
void refuse_to_overwrite_floor_plan(const std::filesystem::path& out, const std::filesystem::path& floor_plan,
                                    const std::string& what);
// The same for every level's floor plan image of `map`.
void refuse_to_overwrite_floor_plans(const std::filesystem::path& out, const SemanticMap& map,
                                     const std::string& what);

// Rewrites every level's floor plan reference so that it stays valid when the map is written
// to `out_file`, in another folder perhaps.
void rebase_floor_plan_images(SemanticMap& map, const std::filesystem::path& out_file);

// What a command that edits a map does with the result: rewrites the map itself (`in_place`,
// native maps only), writes it to `out` (floor plan references rebased), or, with neither,
// says that nothing was written. Prints which, to stdout.
void write_edited_map(SemanticMap& map, const std::string& out, bool in_place);

// The index of the level with id `level` (--level); "" = the first. Error when absent.
[[nodiscard]] size_t level_index(const SemanticMap& map, const std::string& level);

}  // namespace floorcue::cli
