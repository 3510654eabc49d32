#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "core/cad/cad_flags.hpp"

namespace floorcue::cli {

// Shared by `floorcue cad import|reimport` and `floorcue new PLAN.dxf` (cli/new_cmd.cpp).

// --resolution, --units, --wall-layers, --door-layers, --label-layers, --ignore-layers,
// --door-blocks, --blocks.
void add_cad_option_flags(CLI::App& sub, CadOptionFlags& flags);
// The same without --resolution (for `floorcue new`, whose --resolution serves images too).
void add_cad_drawing_flags(CLI::App& sub, CadOptionFlags& flags);
// Only the layer flags (for `floorcue cad layers`).
void add_cad_layer_flags(CLI::App& sub, CadOptionFlags& flags);

// True for a .dxf, .dwg or .svg file name.
[[nodiscard]] bool is_cad_drawing_path(const std::string& path);

// `floorcue new PLAN.dxf -o MAP.floorcue.json`: imports the drawing and writes the map and its
// floor plan image; refuses to replace an existing map unless `force`. `base` holds the options
// the flags do not set (e.g. the room segmentation of `new`). Returns the exit code.
int run_new_from_cad(const std::string& drawing, const std::string& output, bool force,
                     const CadOptionFlags& flags, const std::string& preview = "",
                     const CadImportOptions& base = {});

}  // namespace floorcue::cli
