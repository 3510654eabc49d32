#pragma once

#include <filesystem>
#include <string>

#include "core/cad/cad_drawing.hpp"

namespace floorcue::cad_gdal {

// Reads a drawing through GDAL/OGR (only built when GDAL is found; see core/CMakeLists.txt).
// `format` is "DXF" (OGR driver DXF), "DWG" (driver CAD, AutoCAD R2000 only) or "SVG" (driver
// SVG, which reads the Cloudmade vector dialect only). floorcue::Error names the file and passes
// on what GDAL said when the file cannot be opened.
[[nodiscard]] CadDrawing read_drawing(const std::filesystem::path& path, const std::string& format);

}  // namespace floorcue::cad_gdal
