#include "core/localization/localization_map.hpp"

#include "core/common/error.hpp"
#include "core/map/map_server.hpp"
#include "core/visibility/visibility_map.hpp"

namespace floorcue {

SemanticMap semantic_map_from_map_server(const std::filesystem::path& yaml_path) {
  const MapServerParams params = load_map_server_yaml(yaml_path);
  std::filesystem::path image = params.image;
  if (image.is_relative()) image = yaml_path.parent_path() / image;
  SemanticMap map;
  map.name = yaml_path.stem().string();
  map.classes = default_classes();
  map.categories = default_categories();
  map.path = yaml_path;
  Level level;
  level.id = "0";
  level.name = map.name;
  level.floor_plan.image = image.string();
  level.floor_plan.params = params;
  level.floor_plan.grid = load_occupancy_grid(image, params);
  map.levels.push_back(std::move(level));
  return map;
}

BearingMasks bearing_masks_from(const VisibilityMap& visibility, size_t num_classes) {
  if (visibility.bins() > BearingMasks::kMaxBins) {
    throw Error("the localizer handles visibility maps of up to 64 bins, this one has " +
                std::to_string(visibility.bins()));
  }
  BearingMasks masks(visibility.width_px(), visibility.height_px(), visibility.bins(), static_cast<int>(num_classes));
  const int classes = static_cast<int>(num_classes);
  for (int row = 0; row < visibility.height_px(); ++row) {
    for (int col = 0; col < visibility.width_px(); ++col) {
      for (int c = 0; c < classes; ++c) {
        if (!visibility.any_visible(col, row, c)) continue;
        masks.set(col, row, c, visibility.visible_bins(col, row, c).lo);
      }
    }
  }
  return masks;
}

}  // namespace floorcue
