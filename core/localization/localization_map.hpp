#pragma once

#include <filesystem>

#include "core/localization/bearing_masks.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue {

class VisibilityMap;

// A plain map_server map (YAML + image, e.g. a gmapping map) as a semantic map with one
// level, the paper's classes and categories, and no rooms or objects: enough for mcl.
[[nodiscard]] SemanticMap semantic_map_from_map_server(const std::filesystem::path& yaml_path);

// The localizer's copy of one level's visibility map (core/visibility), cell for cell: one
// bin mask per map class (dynamic classes stay empty). Throws floorcue::Error when the map
// has more than 64 bins.
[[nodiscard]] BearingMasks bearing_masks_from(const VisibilityMap& visibility, size_t num_classes);

}  // namespace floorcue
