#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/map/geometry.hpp"

namespace floorcue {

// A CAD drawing as the importer sees it, whatever the file format (docs/cad-import.md). It is
// filled by read_cad_drawing() (core/cad/cad_reader.hpp, through GDAL/OGR) and can be built by
// hand in tests. All coordinates are DRAWING units (see cad_units.hpp), x right, y up.

enum class CadEntityType {
  kLine,
  kPolyline,  // LWPOLYLINE / POLYLINE
  kArc,
  kCircle,
  kEllipse,
  kSpline,
  kHatch,
  kSolid,  // SOLID / TRACE / 3DFACE: filled
  kText,
  kMText,
  kInsert,     // a block reference
  kDimension,  // dimensions and leaders (GDAL explodes them into lines, arrows and text)
  kPoint,
  kOther,
};

[[nodiscard]] const char* to_string(CadEntityType type);

using CadPath = std::vector<Point2>;  // a polyline; a closed one repeats its first point at the end
using CadArea = std::vector<CadPath>;  // a filled area: outer ring then holes (even-odd)

// One piece of drawn geometry (blocks already exploded: a block reference's pieces carry the
// reference's handle and `in_block` = true).
struct CadEntity {
  std::string layer;
  CadEntityType type = CadEntityType::kOther;
  std::string handle;  // DXF entity handle ("" when the format has none)
  bool in_block = false;
  bool annotation = false;  // a piece of a dimension or leader: never a wall
  std::vector<CadPath> paths;
  std::vector<CadArea> areas;
  double width = 0.0;  // polyline width (the widest one given), drawing units; 0 = hairline
  std::string text;    // TEXT / MTEXT content, lines separated by '\n'
  Point2 position = Point2::Zero();  // text anchor (insertion point)
};

// A block reference (INSERT): where it is; its geometry is the entities with its handle.
struct CadInsert {
  std::string handle;
  std::string block;  // block name as written
  std::string layer;
  Point2 position = Point2::Zero();
  double rotation_deg = 0.0;
};

// Per-layer statistics of the drawing as written (blocks and dimensions counted once each).
struct CadLayerInfo {
  std::string name;
  std::map<std::string, int> counts;  // entity type name (to_string) -> count
  [[nodiscard]] int total() const;
};

struct CadDrawing {
  std::filesystem::path path;
  std::string format;           // "DXF", "DWG" or "SVG"
  std::optional<int> insunits;  // the drawing's $INSUNITS code, when it has one
  std::vector<CadEntity> entities;
  std::vector<CadInsert> inserts;
  std::vector<CadLayerInfo> layers;  // sorted by name
  std::vector<std::string> notes;    // what the reader could not carry over (e.g. DWG blocks)
};

// Indices into drawing.entities by handle (entities without a handle are left out): the exploded
// geometry of a block reference is entities_by_handle(d)[insert.handle].
[[nodiscard]] std::map<std::string, std::vector<size_t>> entities_by_handle(const CadDrawing& drawing);

// Bounding box of a set of paths and areas in drawing units (invalid Rect when empty).
[[nodiscard]] Rect bounding_box(const CadEntity& entity);

}  // namespace floorcue
