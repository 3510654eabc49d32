#pragma once

#include <filesystem>
#include <optional>

#include "core/map/semantic_map.hpp"

namespace floorcue::editor {

// A new map from a bare floor plan: either a map_server YAML (which names the image and its
// parameters) or an image with a resolution and origin typed in by the user.
struct NewMapRequest {
  std::optional<std::filesystem::path> yaml;  // when set, `image`, resolution and origin are unused
  std::filesystem::path image;
  double resolution_m_per_px = 0.05;
  double origin_x_m = 0.0;
  double origin_y_m = 0.0;
};

// One level with the floor plan loaded, rooms segmented automatically (unnamed, no category),
// the paper's default classes and categories and no objects; the image path is absolute and
// map.path empty (the map was never saved).
// Throws floorcue::Error when the YAML or the image cannot be read.
[[nodiscard]] SemanticMap new_map_from_floor_plan(const NewMapRequest& request);

}  // namespace floorcue::editor
