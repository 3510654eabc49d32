#include "core/cad/cad_drawing.hpp"

#include <algorithm>

namespace floorcue {

const char* to_string(CadEntityType type) {
  switch (type) {
    case CadEntityType::kLine: return "LINE";
    case CadEntityType::kPolyline: return "POLYLINE";
    case CadEntityType::kArc: return "ARC";
    case CadEntityType::kCircle: return "CIRCLE";
    case CadEntityType::kEllipse: return "ELLIPSE";
    case CadEntityType::kSpline: return "SPLINE";
    case CadEntityType::kHatch: return "HATCH";
    case CadEntityType::kSolid: return "SOLID";
    case CadEntityType::kText: return "TEXT";
    case CadEntityType::kMText: return "MTEXT";
    case CadEntityType::kInsert: return "INSERT";
    case CadEntityType::kDimension: return "DIMENSION";
    case CadEntityType::kPoint: return "POINT";
    case CadEntityType::kOther: return "OTHER";
  }
  return "OTHER";
}

int CadLayerInfo::total() const {
  int n = 0;
  for (const auto& [type, count] : counts) n += count;
  return n;
}

std::map<std::string, std::vector<size_t>> entities_by_handle(const CadDrawing& drawing) {
  std::map<std::string, std::vector<size_t>> index;
  for (size_t i = 0; i < drawing.entities.size(); ++i) {
    const std::string& h = drawing.entities[i].handle;
    if (!h.empty()) index[h].push_back(i);
  }
  return index;
}

Rect bounding_box(const CadEntity& entity) {
  Rect box{1.0, 1.0, -1.0, -1.0};
  bool any = false;
  const auto add = [&](const Point2& p) {
    if (!any) {
      box = {p.x(), p.y(), p.x(), p.y()};
      any = true;
      return;
    }
    box.x_min_m = std::min(box.x_min_m, p.x());
    box.y_min_m = std::min(box.y_min_m, p.y());
    box.x_max_m = std::max(box.x_max_m, p.x());
    box.y_max_m = std::max(box.y_max_m, p.y());
  };
  for (const CadPath& path : entity.paths)
    for (const Point2& p : path) add(p);
  for (const CadArea& area : entity.areas)
    for (const CadPath& ring : area)
      for (const Point2& p : ring) add(p);
  return box;
}

}  // namespace floorcue
