#pragma once

// GDAL helpers shared by the drawing readers in this folder (internal to core/cad/gdal/).

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <filesystem>
#include <initializer_list>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/cad/cad_drawing.hpp"

namespace floorcue::cad_gdal {

// Collects GDAL's error and warning messages while alive (instead of printing them to stderr).
class ErrorCapture {
 public:
  ErrorCapture();
  ~ErrorCapture();
  ErrorCapture(const ErrorCapture&) = delete;
  ErrorCapture& operator=(const ErrorCapture&) = delete;
  // The failures (or, when there are none, the warnings) joined into one line.
  [[nodiscard]] std::string summary() const;

  std::vector<std::string> failures;
  std::vector<std::string> warnings;
};

// Sets GDAL configuration options for this thread while alive, restoring the old values after.
// (GDAL 3.6's DXF driver takes INLINE_BLOCKS and friends as configuration options only.)
class ScopedConfig {
 public:
  explicit ScopedConfig(std::initializer_list<std::pair<const char*, const char*>> options);
  ~ScopedConfig();
  ScopedConfig(const ScopedConfig&) = delete;
  ScopedConfig& operator=(const ScopedConfig&) = delete;

 private:
  std::vector<std::pair<std::string, std::string>> old_;  // key, value before
  std::vector<bool> was_set_;                             // false: was unset
};

struct DatasetCloser {
  void operator()(GDALDataset* ds) const { GDALClose(ds); }
};
using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

struct FeatureDeleter {
  void operator()(OGRFeature* f) const { OGRFeature::DestroyFeature(f); }
};
using FeaturePtr = std::unique_ptr<OGRFeature, FeatureDeleter>;

// Opens `path` with exactly one OGR driver; floorcue::Error with GDAL's message on failure.
[[nodiscard]] DatasetPtr open_vector(const std::filesystem::path& path, const char* driver,
                                     const std::string& what);

// Appends the geometry, made linear (arcs tessellated) and 2D, to the entity: points set its
// position, lines become paths, polygons areas. Collections are walked.
void add_geometry(const OGRGeometry* geometry, CadEntity& entity);

// A string field by name, "" when the layer has no such field or it is unset.
[[nodiscard]] std::string string_field(const OGRFeature& feature, const char* name);

}  // namespace floorcue::cad_gdal
