#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/map/semantic_map.hpp"
#include "core/visibility/visibility_map.hpp"

namespace floorcue {

// The visibility cache file: the visibility maps of every level of one map, so that the
// localizer and the editor need not rebuild them. Binary, little-endian:
//
//   "FCVISMAP"            8 bytes, magic
//   u32 version           kVisibilityCacheVersion
//   u64 file size         of the whole file, checksum included
//   u32 level count, then per level:
//     level id (u32 length + bytes), u32 bins, f64 max range (m),
//     i32 width, i32 height, f64 resolution, f64 origin x, f64 origin y,
//     u32 class count + i32 slot per class (-1 = not modelled),
//     u64 grid hash, u64 classes hash, u64 objects hash (content_hash.hpp),
//     u32 footprint count + 5 x i32 (slot, col min, row min, col max, row max) each,
//     u32 band count + (u64 size + record bytes) each, then u32 offset per cell
//   u32 CRC-32 (zlib) of every byte before it
//
// The magic, version, size and trailing checksum keep their place in every version. Reading
// checks, in order: magic, size (truncated?), checksum (any flipped bit), version, then every
// field against the others (VisibilityMap::from_layout). Any failure is a floorcue::Error naming
// the file, whose message starts "visibility cache " and then "truncated", "corrupt", "is not a
// floorcue visibility cache" or "unsupported".
inline constexpr uint32_t kVisibilityCacheVersion = 1;

[[nodiscard]] std::string serialize_visibility(const std::vector<VisibilityMap>& levels);
// `file` only names the source in errors.
[[nodiscard]] std::vector<VisibilityMap> parse_visibility(std::string_view bytes, const std::string& file);

// Atomic write (write_file_atomic) / read with the checks above; errors name the file.
void save_visibility_cache(const std::filesystem::path& file, const std::vector<VisibilityMap>& levels);
[[nodiscard]] std::vector<VisibilityMap> load_visibility_cache(const std::filesystem::path& file);

// "" when `vis` was built from level `level_index` of `map` as it is now (same grid, class list
// and object footprints) and, when `config` is given, with its bins and range; otherwise why
// not, e.g. "objects changed since the cache was built".
[[nodiscard]] std::string stale_reason(const VisibilityMap& vis, const SemanticMap& map, size_t level_index,
                                       const std::optional<VisibilityConfig>& config = std::nullopt);

// `floorcue visibility check`: does `file` hold an up-to-date visibility map for every level?
struct CacheCheck {
  enum class Status { kMatch, kStale, kCorrupt };
  Status status = Status::kMatch;
  std::string reason;  // "" for kMatch
};
[[nodiscard]] CacheCheck check_visibility_cache(const std::filesystem::path& file, const SemanticMap& map,
                                                const std::optional<VisibilityConfig>& config = std::nullopt);

// Where a map's cache lives by default: beside the map file, "<stem>.visibility" (a native map
// "office.floorcue.json" gives "office.visibility"); for a MAPhisto folder, inside it.
[[nodiscard]] std::filesystem::path default_visibility_cache_path(const std::filesystem::path& map_path);

// What the localizer and the editor call: the cache's maps when the file matches `map` and
// `config`, else freshly built ones (all levels), written back to `file` when `write_back`.
struct CachedVisibility {
  std::vector<VisibilityMap> levels;
  bool from_cache = false;
  std::string rebuilt_because;  // why the cache was not used ("" when it was)
};
[[nodiscard]] CachedVisibility load_or_build_visibility(const SemanticMap& map, const VisibilityConfig& config,
                                                        const std::filesystem::path& file, bool write_back = true);

// All levels of a map (levels without a grid throw, as in VisibilityMap::build).
[[nodiscard]] std::vector<VisibilityMap> build_all_levels(const SemanticMap& map, const VisibilityConfig& config);

}  // namespace floorcue
