// libfloorcue_formats.so, the formats plugin (core/formats/formats_plugin.hpp): built by
// core/CMakeLists.txt from this file and core/cad/gdal/, never part of floorcue_core.
#include <opencv2/imgcodecs.hpp>

#include <vector>

#include "core/formats/formats_plugin.hpp"

#ifdef FLOORCUE_HAVE_GDAL
#include "core/cad/gdal/gdal_reader.hpp"
#endif

namespace floorcue {

namespace {

FormatsPluginResult failure(std::string message, SourceLocation where = {}) {
  return {false, std::move(message), std::move(where)};
}

FormatsPluginResult read_drawing(const std::filesystem::path& path, const std::string& format,
                                 CadDrawing& drawing) {
  try {
#ifdef FLOORCUE_HAVE_GDAL
    drawing = cad_gdal::read_drawing(path, format);
    return {};
#else
    (void)format;
    (void)drawing;
    return failure("this build of floorcue has no CAD support (GDAL was not found when it was built)",
                   {path.string()});
#endif
  } catch (const Error& e) {
    return failure(e.message(), e.where());
  } catch (const std::exception& e) {
    return failure(std::string("GDAL could not read the drawing: ") + e.what(), {path.string()});
  }
}

FormatsPluginResult read_image(const std::filesystem::path& path, int flags, cv::Mat& image) {
  try {
    image = cv::imread(path.string(), flags);
    return {};
  } catch (const cv::Exception& e) {
    return failure(e.err, {path.string()});
  }
}

FormatsPluginResult encode_image(const std::string& extension, const cv::Mat& image, std::string& bytes) {
  try {
    std::vector<uchar> out;
    if (!cv::imencode(extension, image, out))
      return failure("OpenCV cannot encode the image as " + extension);
    bytes.assign(out.begin(), out.end());
    return {};
  } catch (const cv::Exception& e) {
    return failure("OpenCV cannot encode the image as " + extension + ": " + e.err);
  }
}

}  // namespace

}  // namespace floorcue

extern "C" __attribute__((visibility("default"))) const floorcue::FormatsPlugin* floorcue_formats_plugin() {
  static const floorcue::FormatsPlugin plugin = [] {
    floorcue::FormatsPlugin p;
    p.abi_version = floorcue::kFormatsPluginAbi;
    p.size = sizeof(floorcue::FormatsPlugin);
#ifdef FLOORCUE_HAVE_GDAL
    p.has_gdal = true;
#endif
    p.read_drawing = floorcue::read_drawing;
    p.read_image = floorcue::read_image;
    p.encode_image = floorcue::encode_image;
    return p;
  }();
  return &plugin;
}
