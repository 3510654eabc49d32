// Deciding whether a visibility cache still fits a map, and reusing it when it does.

#include <system_error>

#include "core/common/atomic_write.hpp"
#include "core/common/error.hpp"
#include "core/visibility/content_hash.hpp"
#include "core/visibility/visibility_cache.hpp"

namespace floorcue {

std::string stale_reason(const VisibilityMap& vis, const SemanticMap& map, size_t level_index,
                         const std::optional<VisibilityConfig>& config) {
  if (level_index >= map.levels.size()) return "the map has no level " + std::to_string(level_index);
  const Level& level = map.levels[level_index];
  if (level.id != vis.level_id()) return "it is for level '" + vis.level_id() + "', the map's is '" + level.id + "'";
  if (config && config->bins != vis.bins()) {
    return "it has " + std::to_string(vis.bins()) + " bins, " + std::to_string(config->bins) + " are wanted";
  }
  if (config && config->max_range_m != vis.max_range_m()) {
    return "its maximum range is " + std::to_string(vis.max_range_m()) + " m, " + std::to_string(config->max_range_m) +
           " m is wanted";
  }
  const OccupancyGrid& grid = level.floor_plan.grid;
  if (grid.empty()) return "level '" + level.id + "' has no floor plan grid loaded";
  if (grid_content_hash(grid) != vis.grid_hash()) return "the floor plan grid changed since it was built";
  if (classes_content_hash(map) != vis.classes_hash()) return "the class list changed since it was built";
  const ClassSlots slots = ClassSlots::of(map);
  if (footprints_content_hash(footprints_of(map, level.objects, grid, slots)) != vis.objects_hash()) {
    return "objects changed since it was built";
  }
  return "";
}

namespace {

// "" when `levels` fit every level of `map`, else why not.
std::string levels_stale_reason(const std::vector<VisibilityMap>& levels, const SemanticMap& map,
                                const std::optional<VisibilityConfig>& config) {
  if (levels.size() != map.levels.size()) {
    return "it holds " + std::to_string(levels.size()) + " level(s), the map has " + std::to_string(map.levels.size());
  }
  for (size_t i = 0; i < levels.size(); ++i) {
    const std::string why = stale_reason(levels[i], map, i, config);
    if (!why.empty()) return "level '" + map.levels[i].id + "': " + why;
  }
  return "";
}

}  // namespace

CacheCheck check_visibility_cache(const std::filesystem::path& file, const SemanticMap& map,
                                  const std::optional<VisibilityConfig>& config) {
  const std::string bytes = read_file(file);  // I/O errors are not findings: they propagate
  std::vector<VisibilityMap> levels;
  try {
    levels = parse_visibility(bytes, file.string());
  } catch (const Error& e) {
    return {CacheCheck::Status::kCorrupt, e.what()};
  }
  const std::string why = levels_stale_reason(levels, map, config);
  if (why.empty()) return {};
  return {CacheCheck::Status::kStale, file.string() + ": stale visibility cache: " + why};
}

std::filesystem::path default_visibility_cache_path(const std::filesystem::path& map_path) {
  std::error_code ec;
  if (std::filesystem::is_directory(map_path, ec)) return map_path / "floor.visibility";
  std::filesystem::path stem = map_path.filename();
  for (const char* suffix : {".json", ".floorcue", ".config"}) {
    if (stem.extension() == suffix) stem = stem.stem();
  }
  return map_path.parent_path() / (stem.string() + ".visibility");
}

std::vector<VisibilityMap> build_all_levels(const SemanticMap& map, const VisibilityConfig& config) {
  std::vector<VisibilityMap> levels;
  levels.reserve(map.levels.size());
  for (size_t i = 0; i < map.levels.size(); ++i) levels.push_back(VisibilityMap::build(map, i, config));
  return levels;
}

CachedVisibility load_or_build_visibility(const SemanticMap& map, const VisibilityConfig& config,
                                          const std::filesystem::path& file, bool write_back) {
  CachedVisibility out;
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) {
    out.rebuilt_because = file.string() + " does not exist";
  } else {
    try {
      out.levels = load_visibility_cache(file);
      out.rebuilt_because = levels_stale_reason(out.levels, map, config);
      if (!out.rebuilt_because.empty()) out.rebuilt_because = file.string() + ": stale: " + out.rebuilt_because;
    } catch (const Error& e) {
      out.rebuilt_because = e.what();
    }
  }
  if (out.rebuilt_because.empty()) {
    out.from_cache = true;
    return out;
  }
  out.levels = build_all_levels(map, config);
  if (write_back) save_visibility_cache(file, out.levels);
  return out;
}

}  // namespace floorcue
