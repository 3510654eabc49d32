// DXF through GDAL's DXF driver, read twice (docs/cad-import.md, "How a DXF is read"):
//   pass 1, blocks inlined: every piece of geometry in world coordinates, block content carrying
//           the handle of its INSERT, entities on layer "0" inside a block on the INSERT's layer;
//   pass 2, blocks not inlined: the INSERTs themselves (block name, position, rotation) and the
//           entities as written, for the layer statistics.
// GDAL always explodes dimensions and leaders into several features with one handle; a handle
// with several features in pass 2 that is not an INSERT is such an annotation.

#include <algorithm>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>

#include <cpl_conv.h>

#include "core/cad/dxf_header.hpp"
#include "core/cad/gdal/gdal_reader.hpp"
#include "core/cad/gdal/gdal_support.hpp"
#include "core/common/error.hpp"

namespace floorcue::cad_gdal {

namespace {

// The most specific AutoCAD subclass GDAL reports names the entity type.
CadEntityType type_from_subclasses(const std::string& subclasses) {
  static const std::pair<const char*, CadEntityType> kTypes[] = {
      {"AcDbBlockReference", CadEntityType::kInsert}, {"AcDbDimension", CadEntityType::kDimension},
      {"AcDbLeader", CadEntityType::kDimension},      {"AcDbMLeader", CadEntityType::kDimension},
      {"AcDbHatch", CadEntityType::kHatch},           {"AcDbMText", CadEntityType::kMText},
      {"AcDbAttribute", CadEntityType::kText},        {"AcDbText", CadEntityType::kText},
      {"AcDbArc", CadEntityType::kArc},               {"AcDbCircle", CadEntityType::kCircle},
      {"AcDbEllipse", CadEntityType::kEllipse},       {"AcDbSpline", CadEntityType::kSpline},
      {"AcDbPolyline", CadEntityType::kPolyline},     {"AcDb2dPolyline", CadEntityType::kPolyline},
      {"AcDb3dPolyline", CadEntityType::kPolyline},   {"AcDbLine", CadEntityType::kLine},
      {"AcDbTrace", CadEntityType::kSolid},           {"AcDbFace", CadEntityType::kSolid},
      {"AcDbPoint", CadEntityType::kPoint},
  };
  for (const auto& [name, type] : kTypes) {
    const std::string key = name;
    const size_t at = subclasses.find(key);
    // Whole subclass names only ("AcDbText" must not match "AcDbMText").
    if (at != std::string::npos && (at == 0 || subclasses[at - 1] == ':') &&
        (at + key.size() == subclasses.size() || subclasses[at + key.size()] == ':'))
      return type;
  }
  return CadEntityType::kOther;
}

// Polyline widths from the raw group codes GDAL passes on: 43 constant width, 40/41 start/end
// widths (per vertex, or the POLYLINE's defaults). The widest one stands for the whole polyline.
double polyline_width(const OGRFeature& feature) {
  const int i = feature.GetFieldIndex("RawCodeValues");
  if (i < 0 || !feature.IsFieldSetAndNotNull(i)) return 0.0;
  double width = 0.0;
  for (char** item = feature.GetFieldAsStringList(i); item != nullptr && *item != nullptr; ++item) {
    std::istringstream in(*item);
    int code = 0;
    double value = 0.0;
    if ((in >> code >> value) && (code == 40 || code == 41 || code == 43)) width = std::max(width, value);
  }
  return width;
}

bool in_paper_space(const OGRFeature& feature) {
  const int i = feature.GetFieldIndex("PaperSpace");
  return i >= 0 && feature.IsFieldSetAndNotNull(i) && feature.GetFieldAsInteger(i) != 0;
}

OGRLayer* entities_layer(GDALDataset& ds, const std::filesystem::path& path) {
  OGRLayer* layer = ds.GetLayerByName("entities");
  if (layer == nullptr) throw Error("GDAL found no entities in the DXF file", {path.string()});
  return layer;
}

struct WrittenEntities {
  std::vector<CadInsert> inserts;
  std::set<std::string> annotation_handles;
  std::vector<CadLayerInfo> layers;
};

// DXF_ENCODING for GDAL: UTF-8 for R2007 and later (dxf_header.hpp), unless the user set one;
// nullptr leaves GDAL to $DWGCODEPAGE.
const char* dxf_encoding(const std::filesystem::path& path) {
  if (CPLGetConfigOption("DXF_ENCODING", nullptr) != nullptr) return CPLGetConfigOption("DXF_ENCODING", nullptr);
  return dxf_text_is_utf8(path) ? "UTF-8" : nullptr;
}

// Pass 2: INSERTs, annotations and layer statistics.
WrittenEntities read_written(const std::filesystem::path& path) {
  ScopedConfig config({{"DXF_INLINE_BLOCKS", "FALSE"}, {"DXF_ENCODING", dxf_encoding(path)}});
  DatasetPtr ds = open_vector(path, "DXF", "DXF drawing");
  WrittenEntities out;
  std::map<std::string, std::pair<std::string, CadEntityType>> first_of_handle;  // layer, type
  std::map<std::string, int> pieces;
  std::map<std::string, std::map<std::string, int>> counts;
  std::set<std::string> insert_handles;
  OGRLayer* layer = entities_layer(*ds, path);
  layer->ResetReading();
  while (FeaturePtr f{layer->GetNextFeature()}) {
    if (in_paper_space(*f)) continue;
    const std::string layer_name = string_field(*f, "Layer");
    const CadEntityType type = type_from_subclasses(string_field(*f, "SubClasses"));
    const std::string handle = string_field(*f, "EntityHandle");
    if (type == CadEntityType::kInsert) {
      CadInsert insert{handle, string_field(*f, "BlockName"), layer_name, Point2::Zero(), 0.0};
      CadEntity where;
      add_geometry(f->GetGeometryRef(), where);
      insert.position = where.position;
      const int angle = f->GetFieldIndex("BlockAngle");
      if (angle >= 0 && f->IsFieldSetAndNotNull(angle)) insert.rotation_deg = f->GetFieldAsDouble(angle);
      out.inserts.push_back(insert);
      insert_handles.insert(handle);
    }
    if (handle.empty() || !first_of_handle.count(handle)) {
      if (!handle.empty()) first_of_handle[handle] = {layer_name, type};
      ++counts[layer_name][to_string(type)];
    }
    if (!handle.empty()) ++pieces[handle];
  }
  for (const auto& [handle, n] : pieces) {
    if (n < 2 || insert_handles.count(handle)) continue;
    out.annotation_handles.insert(handle);
    const auto& [layer_name, type] = first_of_handle[handle];
    auto& c = counts[layer_name];
    if (--c[to_string(type)] == 0) c.erase(to_string(type));
    ++c[to_string(CadEntityType::kDimension)];
  }
  for (auto& [name, c] : counts) out.layers.push_back({name, std::move(c)});
  return out;
}

// Pass 1: all geometry with blocks inlined.
void read_inlined(const std::filesystem::path& path, const WrittenEntities& written, CadDrawing& drawing) {
  ScopedConfig config({{"DXF_INLINE_BLOCKS", "TRUE"},
                       {"DXF_ENCODING", dxf_encoding(path)},
                       {"DXF_MERGE_BLOCK_GEOMETRIES", "FALSE"},
                       {"DXF_INCLUDE_RAW_CODE_VALUES", "TRUE"}});
  DatasetPtr ds = open_vector(path, "DXF", "DXF drawing");
  std::set<std::string> insert_handles;
  for (const CadInsert& i : written.inserts) insert_handles.insert(i.handle);
  OGRLayer* layer = entities_layer(*ds, path);
  layer->ResetReading();
  while (FeaturePtr f{layer->GetNextFeature()}) {
    if (in_paper_space(*f)) continue;
    CadEntity e;
    e.layer = string_field(*f, "Layer");
    e.type = type_from_subclasses(string_field(*f, "SubClasses"));
    e.handle = string_field(*f, "EntityHandle");
    e.in_block = insert_handles.count(e.handle) > 0;
    e.annotation = written.annotation_handles.count(e.handle) > 0 || e.type == CadEntityType::kDimension;
    if (e.type == CadEntityType::kText || e.type == CadEntityType::kMText) e.text = string_field(*f, "Text");
    if (e.type == CadEntityType::kPolyline) e.width = polyline_width(*f);
    add_geometry(f->GetGeometryRef(), e);
    drawing.entities.push_back(std::move(e));
  }
  // A metadata domain newer GDAL versions fill; GDAL 3.6 does not, hence dxf_header.hpp.
  if (const char* units = ds->GetMetadataItem("$INSUNITS", "DXF_HEADER_VARIABLES")) {
    drawing.insunits = std::atoi(units);
  }
}

}  // namespace

CadDrawing read_dxf(const std::filesystem::path& path) {
  CadDrawing drawing;
  drawing.path = path;
  drawing.format = "DXF";
  WrittenEntities written = read_written(path);
  read_inlined(path, written, drawing);
  if (!drawing.insunits) drawing.insunits = read_dxf_insunits(path);
  drawing.inserts = std::move(written.inserts);
  drawing.layers = std::move(written.layers);
  return drawing;
}

}  // namespace floorcue::cad_gdal
