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

// The plugin, loaded once per process (thread-safe), or nullptr when it cannot be loaded. It is
// looked for at $FLOORCUE_FORMATS_PLUGIN (a file) when that is set, else beside the program
// (../lib/floorcue/ from its folder, as installed, and so in the build tree too), else in the
// build tree and the install prefix this floorcue was built for.
[[nodiscard]] const FormatsPlugin* formats_plugin();

// Where it was loaded from, or why not: the paths tried and what dlopen said.
[[nodiscard]] std::string formats_plugin_status();

// The plugin, or floorcue::Error at `where` saying that `what_for` needs it, and
// formats_plugin_status().
[[nodiscard]] const FormatsPlugin& require_formats_plugin(const std::string& what_for,
                                                          const SourceLocation& where = {});

// Throws floorcue::Error for a failed result.
void throw_if_failed(const FormatsPluginResult& result);

}  // namespace floorcue
