#include "core/cad/gdal/gdal_support.hpp"

#include <cpl_conv.h>
#include <cpl_error.h>

#include <mutex>

#include "core/common/error.hpp"

namespace floorcue::cad_gdal {

namespace {

void CPL_STDCALL collect_error(CPLErr level, CPLErrorNum /*number*/, const char* message) {
  auto* capture = static_cast<ErrorCapture*>(CPLGetErrorHandlerUserData());
  if (capture == nullptr || message == nullptr) return;
  std::string text = message;
  for (char& c : text) {
    if (c == '\n') c = ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  if (level >= CE_Failure) {
    capture->failures.push_back(text);
  } else if (level == CE_Warning) {
    capture->warnings.push_back(text);
  }
}

void register_drivers() {
  static std::once_flag once;
  std::call_once(once, [] { GDALAllRegister(); });
}

void add_path(const OGRLineString& line, CadEntity& entity) {
  CadPath path;
  path.reserve(static_cast<size_t>(line.getNumPoints()));
  for (int i = 0; i < line.getNumPoints(); ++i) path.emplace_back(line.getX(i), line.getY(i));
  if (!path.empty()) entity.paths.push_back(std::move(path));
}

void add_polygon(const OGRPolygon& polygon, CadEntity& entity) {
  CadArea area;
  for (const OGRLinearRing* ring : polygon) {
    CadPath path;
    for (int i = 0; i < ring->getNumPoints(); ++i) path.emplace_back(ring->getX(i), ring->getY(i));
    if (path.size() >= 3) area.push_back(std::move(path));
  }
  if (!area.empty()) entity.areas.push_back(std::move(area));
}

void add_linear(const OGRGeometry& g, CadEntity& entity) {
  switch (wkbFlatten(g.getGeometryType())) {
    case wkbPoint: {
      const auto& p = *g.toPoint();
      entity.position = {p.getX(), p.getY()};
      break;
    }
    case wkbLineString:
    case wkbLinearRing: add_path(*g.toLineString(), entity); break;
    case wkbPolygon: add_polygon(*g.toPolygon(), entity); break;
    case wkbMultiPoint:
    case wkbMultiLineString:
    case wkbMultiPolygon:
    case wkbGeometryCollection:
      for (const OGRGeometry* part : *g.toGeometryCollection()) {
        if (part != nullptr) add_linear(*part, entity);
      }
      break;
    default: break;  // surfaces, TINs...: nothing a floor plan uses
  }
}

}  // namespace

ErrorCapture::ErrorCapture() { CPLPushErrorHandlerEx(collect_error, this); }
ErrorCapture::~ErrorCapture() { CPLPopErrorHandler(); }

std::string ErrorCapture::summary() const {
  const std::vector<std::string>& list = failures.empty() ? warnings : failures;
  std::string out;
  for (const std::string& m : list) {
    if (m.empty()) continue;
    out += (out.empty() ? "" : "; ") + m;
  }
  return out;
}

ScopedConfig::ScopedConfig(std::initializer_list<std::pair<const char*, const char*>> options) {
  for (const auto& [key, value] : options) {
    const char* old = CPLGetThreadLocalConfigOption(key, nullptr);
    old_.emplace_back(key, old == nullptr ? "" : old);
    was_set_.push_back(old != nullptr);
    CPLSetThreadLocalConfigOption(key, value);
  }
}

ScopedConfig::~ScopedConfig() {
  for (size_t i = 0; i < old_.size(); ++i) {
    CPLSetThreadLocalConfigOption(old_[i].first.c_str(), was_set_[i] ? old_[i].second.c_str() : nullptr);
  }
}

DatasetPtr open_vector(const std::filesystem::path& path, const char* driver, const std::string& what) {
  register_drivers();
  ErrorCapture errors;
  const char* const drivers[] = {driver, nullptr};
  DatasetPtr ds(GDALDataset::Open(path.string().c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, drivers,
                                  nullptr, nullptr));
  if (!ds) {
    const std::string why = errors.summary();
    throw Error("cannot read the " + what +
                    (why.empty() ? ": GDAL does not recognise the file as one (empty or not a drawing?)"
                                 : ": GDAL says: " + why),
                {path.string()});
  }
  return ds;
}

void add_geometry(const OGRGeometry* geometry, CadEntity& entity) {
  if (geometry == nullptr || geometry->IsEmpty()) return;
  if (geometry->hasCurveGeometry()) {
    std::unique_ptr<OGRGeometry> linear(geometry->getLinearGeometry());
    if (linear) add_linear(*linear, entity);
    return;
  }
  add_linear(*geometry, entity);
}

std::string string_field(const OGRFeature& feature, const char* name) {
  const int i = feature.GetFieldIndex(name);
  if (i < 0 || !feature.IsFieldSetAndNotNull(i)) return "";
  return feature.GetFieldAsString(i);
}

}  // namespace floorcue::cad_gdal
