#include "core/cad/gdal/gdal_reader.hpp"

#include <cpl_minixml.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <map>

#include "core/cad/gdal/gdal_support.hpp"
#include "core/common/error.hpp"

namespace floorcue::cad_gdal {

CadDrawing read_dxf(const std::filesystem::path& path);  // gdal_dxf.cpp

namespace {

CadEntityType type_from_cad_geometry(const std::string& name) {
  static const std::map<std::string, CadEntityType> kTypes = {
      {"CADLine", CadEntityType::kLine},           {"CADLWPolyline", CadEntityType::kPolyline},
      {"CADPolyline3D", CadEntityType::kPolyline}, {"CADArc", CadEntityType::kArc},
      {"CADCircle", CadEntityType::kCircle},       {"CADEllipse", CadEntityType::kEllipse},
      {"CADSpline", CadEntityType::kSpline},       {"CADSolid", CadEntityType::kSolid},
      {"CADFace3D", CadEntityType::kSolid},        {"CADText", CadEntityType::kText},
      {"CADMText", CadEntityType::kMText},         {"CADPoint", CadEntityType::kPoint},
  };
  const auto it = kTypes.find(name);
  return it == kTypes.end() ? CadEntityType::kOther : it->second;
}

void count(CadDrawing& drawing, const CadEntity& e) {
  for (CadLayerInfo& info : drawing.layers) {
    if (info.name == e.layer) {
      ++info.counts[to_string(e.type)];
      return;
    }
  }
  drawing.layers.push_back({e.layer, {{to_string(e.type), 1}}});
}

// DWG through the CAD driver (libopencad): one OGR layer per CAD layer; no block references.
CadDrawing read_dwg(const std::filesystem::path& path) {
  DatasetPtr ds = open_vector(path, "CAD", "DWG drawing");
  CadDrawing drawing;
  drawing.path = path;
  drawing.format = "DWG";
  for (const char* key : {"$INSUNITS", "INSUNITS"}) {
    if (const char* v = ds->GetMetadataItem(key)) {
      drawing.insunits = std::atoi(v);
      break;
    }
  }
  for (OGRLayer* layer : ds->GetLayers()) {
    layer->ResetReading();
    while (FeaturePtr f{layer->GetNextFeature()}) {
      CadEntity e;
      e.layer = layer->GetName();
      e.type = type_from_cad_geometry(string_field(*f, "cadgeom_type"));
      if (e.type == CadEntityType::kText || e.type == CadEntityType::kMText)
        e.text = string_field(*f, "text");
      add_geometry(f->GetGeometryRef(), e);
      count(drawing, e);
      drawing.entities.push_back(std::move(e));
    }
  }
  drawing.notes.push_back(
      "GDAL's DWG reader (libopencad) does not read block references: blocks (doors, fixtures) are "
      "missing; save the drawing as DXF to import them");
  return drawing;
}

// Whether GDAL's Cloudmade path reader (OGRSVGParseD) ends the path data `d` at a closepath:
// it stops at the first Z, or at an M after the first coordinates (where it ignores the rest).
bool svg_path_data_closes(const char* d) {
  bool seen_number = false;
  for (const char* c = d; *c != '\0'; ++c) {
    if (*c == 'z' || *c == 'Z') return true;
    if ((*c == 'M' || *c == 'm') && seen_number) return false;
    if (*c >= '0' && *c <= '9') seen_number = true;
  }
  return false;
}

// For every <path class="line" d="..."> of the file in document order (the order, and so the
// FIDs, of the SVG driver's "lines" layer): whether its path data is closed with Z. GDAL reads
// such a path as an open line string (closeRings() does nothing on one), which would leave a
// room's outline open on its last side. Empty when the file is no XML that GDAL's parser reads.
std::vector<bool> svg_closed_lines(const std::filesystem::path& path) {
  ErrorCapture quiet;  // a parse failure only means no closepaths are known
  const CPLXMLTreeCloser root(CPLParseXMLFile(path.string().c_str()));
  std::vector<bool> closed;
  const auto walk = [&closed](const auto& self, const CPLXMLNode* node) -> void {
    for (; node != nullptr; node = node->psNext) {
      if (node->eType != CXT_Element) continue;
      if (std::strcmp(node->pszValue, "path") == 0) {
        const char* cls = nullptr;
        const char* d = nullptr;
        for (const CPLXMLNode* a = node->psChild; a != nullptr; a = a->psNext) {
          if (a->eType != CXT_Attribute || a->psChild == nullptr) continue;
          if (std::strcmp(a->pszValue, "class") == 0) cls = a->psChild->pszValue;
          if (std::strcmp(a->pszValue, "d") == 0) d = a->psChild->pszValue;
        }
        if (cls != nullptr && d != nullptr && std::strcmp(cls, "line") == 0) {
          closed.push_back(svg_path_data_closes(d));
        }
      }
      self(self, node->psChild);
    }
  };
  walk(walk, root.get());
  return closed;
}

// SVG through the SVG driver: layers "points", "lines", "polygons"; attributes are the <cm:...>
// child elements. The drawing layer is the attribute "layer", the label text "text" (or "name"),
// the stroke width "width", in drawing units. Lines whose path data ends in Z are closed here.
CadDrawing read_svg(const std::filesystem::path& path) {
  DatasetPtr ds = open_vector(path, "SVG", "SVG drawing");
  const std::vector<bool> closed_lines = svg_closed_lines(path);
  CadDrawing drawing;
  drawing.path = path;
  drawing.format = "SVG";
  for (OGRLayer* layer : ds->GetLayers()) {
    const std::string kind = layer->GetName();
    layer->ResetReading();
    while (FeaturePtr f{layer->GetNextFeature()}) {
      CadEntity e;
      e.layer = string_field(*f, "layer");
      if (e.layer.empty()) e.layer = kind;
      e.text = string_field(*f, "text");
      if (e.text.empty()) e.text = string_field(*f, "name");
      e.type = kind == "polygons" ? CadEntityType::kHatch
               : kind == "lines"  ? CadEntityType::kPolyline
               : e.text.empty()   ? CadEntityType::kPoint
                                  : CadEntityType::kText;
      const std::string width = string_field(*f, "width");
      if (!width.empty()) e.width = std::atof(width.c_str());
      add_geometry(f->GetGeometryRef(), e);
      const GIntBig fid = f->GetFID();
      if (kind == "lines" && fid >= 0 && static_cast<size_t>(fid) < closed_lines.size() &&
          closed_lines[static_cast<size_t>(fid)]) {
        for (CadPath& p : e.paths) {
          if (p.size() > 2 && p.front() != p.back()) p.push_back(p.front());
        }
      }
      count(drawing, e);
      drawing.entities.push_back(std::move(e));
    }
  }
  return drawing;
}

}  // namespace

CadDrawing read_drawing(const std::filesystem::path& path, const std::string& format) {
  CadDrawing drawing = format == "DXF"   ? read_dxf(path)
                       : format == "DWG" ? read_dwg(path)
                       : format == "SVG"
                           ? read_svg(path)
                           : throw Error("unsupported drawing format " + format, {path.string()});
  std::sort(drawing.layers.begin(), drawing.layers.end(),
            [](const CadLayerInfo& a, const CadLayerInfo& b) { return a.name < b.name; });
  return drawing;
}

}  // namespace floorcue::cad_gdal
