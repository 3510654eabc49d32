#pragma once

#include <filesystem>
#include <string>

#include "core/cad/cad_drawing.hpp"

namespace floorcue {

// False when floorcue was built without GDAL (core/CMakeLists.txt): then read_cad_drawing()
// always throws, saying so.
[[nodiscard]] bool cad_support_available();

// "DXF", "DWG" or "SVG" from the file name's extension (any case); "" for anything else.
[[nodiscard]] std::string cad_format_for(const std::filesystem::path& path);

// Reads a DXF, DWG (AutoCAD R2000) or SVG (Cloudmade dialect) drawing through GDAL/OGR
// (docs/cad-import.md). floorcue::Error, naming the file, when it is missing or unreadable, of
// another format, a DWG of another AutoCAD version (the message names it), an SVG that GDAL's
// SVG driver cannot read, or when this build has no CAD support.
[[nodiscard]] CadDrawing read_cad_drawing(const std::filesystem::path& path);

}  // namespace floorcue
