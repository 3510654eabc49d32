#pragma once

#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

#include "core/cad/cad_drawing.hpp"
#include "core/common/error.hpp"

namespace floorcue {

// The formats plugin, libfloorcue_formats.so: the readers and writers that need large libraries,
// loaded on first use. It holds the CAD drawing reader (GDAL/OGR) and every image format but PNG
// and PNM (OpenCV's imgcodecs, image_codec.hpp). Linked into the programs, those two libraries
// and the ~110 more they load cost every floorcue process 40 MiB of resident memory and 0.06 s at
// start, before main; now only the commands that read a drawing or an unusual image pay it
// (docs/benchmarks.md, "visibility build as a whole command").
//
// The plugin is built from this source tree with the same compiler as the program (it is
// installed beside it and versioned with it), so the entry points pass C++ types; each catches
// its own exceptions and returns what went wrong.

struct FormatsPluginResult {
  bool ok = true;
  std::string message;
  SourceLocation where;
};

struct FormatsPlugin {
  int abi_version = 0;
  size_t size = 0;        // sizeof(FormatsPlugin) as the plugin was built
  bool has_gdal = false;  // false: built without GDAL, read_drawing always fails
  // cad_gdal::read_drawing (core/cad/gdal/gdal_reader.hpp).
  FormatsPluginResult (*read_drawing)(const std::filesystem::path& path, const std::string& format,
                                      CadDrawing& drawing) = nullptr;
  // cv::imread(path, flags); an empty image when OpenCV cannot decode the file.
  FormatsPluginResult (*read_image)(const std::filesystem::path& path, int flags, cv::Mat& image) = nullptr;
  // cv::imencode(extension, image); false ok when OpenCV has no encoder for it.
  FormatsPluginResult (*encode_image)(const std::string& extension, const cv::Mat& image,
                                      std::string& bytes) = nullptr;
};

inline constexpr int kFormatsPluginAbi = 1;
// The plugin's one exported symbol: extern "C" const FormatsPlugin* floorcue_formats_plugin().
inline constexpr const char* kFormatsPluginEntry = "floorcue_formats_plugin";

// The plugin, loaded once per process (thread-safe), or nullptr when it cannot be loaded. One
// file is tried, never a second: $FLOORCUE_FORMATS_PLUGIN when that is set (a file the user
// trusts), else formats_plugin_beside() the running program, which is where it is installed and
// where the build tree puts it. It is refused when it or its folder can be changed by anyone but
// root and the user running the program (owned by another user, writable by group or others),
// as ld.so's secure mode does; docs/install.md, "The formats plugin", says why.
[[nodiscard]] const FormatsPlugin* formats_plugin();

// Where the program `program` (a path to the executable) looks for the plugin:
// ../lib/floorcue/libfloorcue_formats.so from its folder, as installed.
[[nodiscard]] std::filesystem::path formats_plugin_beside(const std::filesystem::path& program);

// Where it was loaded from, or why not: the file tried and what was wrong with it.
[[nodiscard]] std::string formats_plugin_status();

// The plugin, or floorcue::Error at `where` saying that `what_for` needs it, and
// formats_plugin_status().
[[nodiscard]] const FormatsPlugin& require_formats_plugin(const std::string& what_for,
                                                          const SourceLocation& where = {});

// Throws floorcue::Error for a failed result.
void throw_if_failed(const FormatsPluginResult& result);

}  // namespace floorcue
