#include "core/cad/cad_reader.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <system_error>

#include "core/common/error.hpp"
#include "core/formats/formats_plugin.hpp"

namespace floorcue {

namespace {

std::string first_bytes(const std::filesystem::path& path, size_t n) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open the drawing", {path.string()});
  std::string bytes(n, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(n));
  bytes.resize(static_cast<size_t>(in.gcount()));
  return bytes;
}

// DWG files start with their version, e.g. "AC1015"; GDAL's CAD driver reads AC1015 only.
void check_dwg_version(const std::filesystem::path& path) {
  static const std::map<std::string, std::string> kReleases = {
      {"AC1012", "R13"},        {"AC1014", "R14"},        {"AC1015", "R2000"},
      {"AC1018", "2004-2006"},  {"AC1021", "2007-2009"},  {"AC1024", "2010-2012"},
      {"AC1027", "2013-2017"},  {"AC1032", "2018 or later"},
  };
  const std::string magic = first_bytes(path, 6);
  if (magic == "AC1015") return;
  const auto it = kReleases.find(magic);
  if (it == kReleases.end()) throw Error("not a DWG file (no AutoCAD version at its start)", {path.string()});
  throw Error("this DWG file is AutoCAD " + it->second + " (" + magic +
                  "); GDAL reads only AutoCAD R2000 (AC1015) DWG files: save it as DXF (or as R2000 DWG)",
              {path.string()});
}

}  // namespace

bool cad_support_available() {
  const FormatsPlugin* plugin = formats_plugin();
  return plugin != nullptr && plugin->has_gdal;
}

std::string cad_format_for(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::toupper(c); });
  if (ext == ".DXF" || ext == ".DWG" || ext == ".SVG") return ext.substr(1);
  return "";
}

CadDrawing read_cad_drawing(const std::filesystem::path& path) {
  const std::string format = cad_format_for(path);
  if (format.empty()) {
    throw Error("not a drawing floorcue reads (expected a .dxf, .dwg or .svg file)", {path.string()});
  }
  const FormatsPlugin& plugin = require_formats_plugin("reading a CAD drawing", {path.string()});
  if (!plugin.has_gdal) {
    throw Error("this build of floorcue has no CAD support (GDAL was not found when it was built)",
                {path.string()});
  }
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw Error("is a folder, expected a drawing file", {path.string()});
  if (!std::filesystem::is_regular_file(path, ec)) throw Error("no such drawing file", {path.string()});
  if (format == "DWG") check_dwg_version(path);
  try {
    CadDrawing drawing;
    throw_if_failed(plugin.read_drawing(path, format, drawing));
    return drawing;
  } catch (const Error&) {
    // GDAL's SVG driver takes only the Cloudmade dialect and says nothing about other SVG files.
    if (format == "SVG" && first_bytes(path, 4096).find("cloudmade.com") == std::string::npos) {
      throw Error("GDAL's SVG driver reads only SVG in the Cloudmade vector form (xmlns:cm=\"http://cloudmade.com/\","
                  " <path class=\"line|polygon\">, <circle class=\"point\">; see docs/cad-import.md); export the "
                  "plan as DXF instead",
                  {path.string()});
    }
    throw;
  }
}

}  // namespace floorcue
