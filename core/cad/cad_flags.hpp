#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "core/cad/cad_import.hpp"

namespace floorcue {

// The import settings as a user types them (command-line flags, editor fields), before they are
// checked: empty / unset means "keep the base value".
struct CadOptionFlags {
  std::optional<double> resolution_m_per_px;
  std::string units;          // "auto", "mm", ...
  std::string wall_layers;    // comma-separated globs
  std::string door_layers;
  std::string label_layers;
  std::string ignored_layers;  // "-" = none
  std::string door_blocks;
  std::string block_classes_file;  // JSON {pattern: class}

  bool operator==(const CadOptionFlags&) const = default;
};

// `base` with the flags that are set applied; floorcue::Error for bad units or a bad block
// class file.
[[nodiscard]] CadImportOptions import_options_from_flags(const CadOptionFlags& flags, CadImportOptions base);

// The floor plan image beside a map: "NAME.png" for NAME.floorcue.json (or NAME.json).
[[nodiscard]] std::string default_floor_plan_image(const std::filesystem::path& map_path);

}  // namespace floorcue
