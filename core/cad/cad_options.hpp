#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "core/cad/cad_import.hpp"

namespace floorcue {

// The import options a map records (cad_source.hpp "options"), so that a re-import reads the
// drawing the same way: resolution, units, layer and block patterns, block classes, margins.
// Keys: resolution, units, wall_layers, door_layers, label_layers, ignored_layers, guess_layers, door_blocks,
// block_classes ({pattern: class}), margin_m, cavity_max_width_m, door_width_m, min_room_area_m2,
// simplify_tolerance_m.
[[nodiscard]] nlohmann::ordered_json to_json(const CadImportOptions& options);

// `base` with every key present in `j` replaced; floorcue::Error naming the key for bad values.
[[nodiscard]] CadImportOptions cad_options_from_json(const nlohmann::ordered_json& j, CadImportOptions base,
                                                     const std::string& file);

}  // namespace floorcue
