#include "core/localization/localization_map.hpp"

#include "core/common/error.hpp"
#include "core/map/map_server.hpp"
#include "core/visibility/visibility_cache.hpp"
#include "core/visibility/visibility_map.hpp"

#include <unistd.h>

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

BearingMasks bearing_masks_from(const VisibilityMap& visibility, size_t num_classes, int rays_per_bin) {
  const int fine = visibility.bins();
  if (rays_per_bin < 1 || fine % rays_per_bin != 0) {
    throw Error("a visibility map of " + std::to_string(fine) + " bins cannot be read with " +
                std::to_string(rays_per_bin) + " rays per bin");
  }
  const int bins = fine / rays_per_bin;
  if (bins > BearingMasks::kMaxBins) {
    throw Error("the localizer handles visibility maps of up to 64 bins, this one has " +
                std::to_string(bins));
  }
  BearingMasks masks(visibility.width_px(), visibility.height_px(), bins, static_cast<int>(num_classes));
  const int classes = static_cast<int>(num_classes);
  const int first = -(rays_per_bin - 1) / 2;  // the rays of bin k: fine bins r k + first ... (centred)
  for (int row = 0; row < visibility.height_px(); ++row) {
    for (int col = 0; col < visibility.width_px(); ++col) {
      for (int c = 0; c < classes; ++c) {
        if (!visibility.any_visible(col, row, c)) continue;
        const BinMask fine_mask = visibility.visible_bins(col, row, c);
        if (rays_per_bin == 1) {
          masks.set(col, row, c, fine_mask.lo);
          continue;
        }
        uint64_t mask = 0;
        for (int k = 0; k < bins; ++k) {
          for (int j = 0; j < rays_per_bin; ++j) {
            if (fine_mask.test(((rays_per_bin * k + first + j) % fine + fine) % fine)) {
              mask |= uint64_t{1} << k;
              break;
            }
          }
        }
        masks.set(col, row, c, mask);
      }
    }
  }
  return masks;
}

VisibilityConfig localizer_visibility_config(const SemanticSection& config, int threads) {
  VisibilityConfig vc;
  vc.bins = config.visibility_bins * config.rays_per_bin;
  vc.threads = std::max(1, threads);
  return vc;
}

LocalizerVisibility load_localizer_visibility(const SemanticMap& map, size_t level,
                                              const SemanticSection& config,
                                              const std::filesystem::path& file, int threads) {
  const VisibilityConfig vc = localizer_visibility_config(config, threads);
  const std::filesystem::path folder = file.has_parent_path() ? file.parent_path() : ".";
  const bool writable = ::access(folder.c_str(), W_OK) == 0;
  CachedVisibility cached = load_or_build_visibility(map, vc, file, writable);
  return {bearing_masks_from(cached.levels.at(level), map.classes.size(), config.rays_per_bin),
          cached.from_cache, cached.rebuilt_because};
}

}  // namespace floorcue
