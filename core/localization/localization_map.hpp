#pragma once

#include <filesystem>

#include <string>

#include "core/localization/bearing_masks.hpp"
#include "core/localization/localizer_config.hpp"
#include "core/map/semantic_map.hpp"
#include "core/visibility/visibility_map.hpp"

namespace floorcue {

class VisibilityMap;

// A plain map_server map (YAML + image, e.g. a gmapping map) as a semantic map with one
// level, the paper's classes and categories, and no rooms or objects: enough for mcl.
[[nodiscard]] SemanticMap semantic_map_from_map_server(const std::filesystem::path& yaml_path);

// The localizer's copy of one level's visibility map (core/visibility), cell for cell: one
// bin mask per map class (dynamic classes stay empty). With `rays_per_bin` r > 1 the
// visibility map has r times the bins, r rays spread over each of the localizer's bins, and
// a bin is visible when any of its rays sees the class. Throws floorcue::Error when the
// result would have more than 64 bins or the visibility map's bins are not a multiple of r.
[[nodiscard]] BearingMasks bearing_masks_from(const VisibilityMap& visibility, size_t num_classes,
                                              int rays_per_bin = 1);

// The semantic model's masks for one level, as `floorcue localize` and `floorcue evaluate`
// use them: the visibility map of `config.semantic` (visibility_bins x rays_per_bin bins)
// read from the cache `file` when it matches the map, else built with `threads` and written
// to `file` when its folder is writable.
struct LocalizerVisibility {
  BearingMasks masks;
  bool from_cache = false;
  std::string rebuilt_because;  // why the cache was not used ("" when it was)
};
// The visibility map the localizer's semantic model reads (`rays_per_bin` rays per bin, so
// visibility_bins * rays_per_bin fine bins): the one in its cache file, which the editor reuses.
[[nodiscard]] VisibilityConfig localizer_visibility_config(const SemanticSection& config, int threads);
[[nodiscard]] LocalizerVisibility load_localizer_visibility(const SemanticMap& map, size_t level,
                                                            const SemanticSection& config,
                                                            const std::filesystem::path& file, int threads);

}  // namespace floorcue
