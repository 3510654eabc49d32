#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "core/map/semantic_map.hpp"

namespace floorcue {

// The native map file, NAME.floorcue.json (schemas/semantic-map.schema.json).
//
// Canonical form (what save writes): keys in a fixed order, rooms and objects sorted by id,
// lengths rounded to 6 decimals (micrometres) and printed in shortest form, one line per
// polygon vertex list and per rectangle. Loading a canonical file and saving it again gives
// the same bytes.

struct LoadOptions {
  bool load_images = true;  // false: leave every FloorPlan::grid empty
};

// Loads and validates a map; every problem is a floorcue::Error naming the file, the line
// and the JSON pointer. References that dangle (unknown class, duplicate id...) are not
// errors here: they are lint findings, so that a broken map can still be opened and fixed.
[[nodiscard]] SemanticMap load_semantic_map(const std::filesystem::path& path,
                                            const LoadOptions& options = {});

// Parses map JSON text that claims to come from `file` (relative image paths are resolved
// against file's folder when loading images).
[[nodiscard]] SemanticMap parse_semantic_map(std::string_view text, const std::filesystem::path& file,
                                             const LoadOptions& options = {});

// (Re)loads the floor plan images of every level from map.base_dir().
void load_floor_plans(SemanticMap& map);

// Brings an older document up to SemanticMap::kVersion (throws for newer ones).
void migrate_semantic_map_json(nlohmann::ordered_json& doc, const std::string& file);

[[nodiscard]] nlohmann::ordered_json to_json(const SemanticMap& map);
[[nodiscard]] std::string to_canonical_text(const SemanticMap& map);

// Writes the canonical text atomically and sets map.path. Does not write floor plan images.
void save_semantic_map(SemanticMap& map, const std::filesystem::path& path);

// "#rrggbb" <-> Rgb.
[[nodiscard]] std::string to_hex(const Rgb& c);
[[nodiscard]] Rgb rgb_from_hex(const std::string& hex);

// Decimals kept for lengths and coordinates in the canonical form.
inline constexpr int kCanonicalDecimals = 6;

}  // namespace floorcue
