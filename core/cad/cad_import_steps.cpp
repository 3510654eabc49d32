#include <algorithm>
#include <set>

#include "core/cad/cad_import_steps.hpp"
#include "core/cad/cad_rooms.hpp"

namespace floorcue::cad_steps {

Diagnostic finding(std::string message, Severity severity) {
  Diagnostic d;
  d.rule = kRule;
  d.severity = severity;
  d.message = std::move(message);
  return d;
}

bool is_linework(CadEntityType t) {
  return t != CadEntityType::kText && t != CadEntityType::kMText && t != CadEntityType::kInsert &&
         t != CadEntityType::kPoint && t != CadEntityType::kDimension;
}

Rect scaled(const Rect& r, double s) { return {r.x_min_m * s, r.y_min_m * s, r.x_max_m * s, r.y_max_m * s}; }

Rect united(const Rect& a, const Rect& b) {
  if (!(a.x_min_m <= a.x_max_m)) return b;
  if (!(b.x_min_m <= b.x_max_m)) return a;
  return {std::min(a.x_min_m, b.x_min_m), std::min(a.y_min_m, b.y_min_m), std::max(a.x_max_m, b.x_max_m),
          std::max(a.y_max_m, b.y_max_m)};
}

std::vector<PlacedInsert> place_inserts(const CadDrawing& drawing, const CadImportOptions& o, double s,
                                        Diagnostics& warnings) {
  const auto index = entities_by_handle(drawing);
  std::vector<PlacedInsert> placed;
  for (const CadInsert& insert : drawing.inserts) {
    const CadLayerRole role = layer_role(o.layers, insert.layer);
    if (role == CadLayerRole::kIgnored) continue;
    PlacedInsert p{&insert, class_for_block(o.block_classes, insert.block), false, {1, 1, -1, -1},
                   insert.handle, "door block '" + insert.block + "' (handle " + insert.handle + ")"};
    // A block on a layer named for doors is a door even when the layer holds walls too.
    const bool door_layer = role == CadLayerRole::kDoor || matches_any(o.layers.doors, insert.layer);
    p.door = p.class_name == kDoorClass ||
             (p.class_name.empty() && (door_layer || matches_any(o.door_blocks, insert.block)));
    if (p.door) p.class_name = kDoorClass;
    if (p.class_name.empty()) continue;
    const auto it = index.find(insert.handle);
    if (it != index.end()) {
      for (const size_t i : it->second) {
        const CadEntity& e = drawing.entities[i];
        if (is_linework(e.type)) p.box_m = united(p.box_m, scaled(bounding_box(e), s));
      }
    }
    if (!p.box_m.valid()) {
      Diagnostic d = finding("block '" + insert.block + "' (handle " + insert.handle + ") draws nothing; no " +
                             p.class_name + " made for it");
      d.x_m = insert.position.x() * s;
      d.y_m = insert.position.y() * s;
      warnings.push_back(d);
      continue;
    }
    placed.push_back(p);
  }
  return placed;
}

namespace {

bool is_text(CadEntityType t) { return t == CadEntityType::kText || t == CadEntityType::kMText; }

// Labels say a name, an area, or only a number (room numbers, dimensions: dropped).
void add_label(const CadEntity& e, double s, Classified& c) {
  const CadLabelText text = read_label_text(e.text);
  if (text.name.empty() && !text.area_m2) {
    ++c.not_names;
    return;
  }
  c.labels.push_back({text.name, e.position * s, text.area_m2, text.area_text});
}

}  // namespace

Classified classify(const CadDrawing& drawing, const CadImportOptions& o, const std::vector<PlacedInsert>& placed,
                    double s) {
  std::set<std::string> object_handles;
  for (const PlacedInsert& p : placed) object_handles.insert(p.handle);
  Classified c;
  std::vector<const CadEntity*> loose;  // linework on wall and door layers outside blocks
  for (const CadEntity& e : drawing.entities) {
    if (e.annotation) continue;
    const CadLayerRole role = layer_role(o.layers, e.layer);
    if (role == CadLayerRole::kIgnored) continue;
    const bool object_piece = e.in_block && object_handles.count(e.handle) > 0;
    if (is_linework(e.type) && !e.in_block && (role == CadLayerRole::kWall || role == CadLayerRole::kDoor)) {
      loose.push_back(&e);
    } else if (is_linework(e.type) && (role == CadLayerRole::kDoor || object_piece)) {
      c.door_lines.push_back(&e);
    } else if (is_linework(e.type) && role == CadLayerRole::kWall) {
      c.walls.push_back(&e);
    } else if (is_text(e.type) && (role == CadLayerRole::kLabel || role == CadLayerRole::kWall) && !e.text.empty()) {
      add_label(e, s, c);
    }
  }
  c.swings = find_door_swings(loose, s, o.door_swings);
  std::set<const CadEntity*> swing_pieces;
  for (const CadDoorSwing& d : c.swings) swing_pieces.insert(d.pieces.begin(), d.pieces.end());
  for (const CadEntity* e : loose) {
    if (swing_pieces.count(e)) {
      c.door_lines.push_back(e);
    } else if (layer_role(o.layers, e->layer) == CadLayerRole::kDoor) {
      c.door_lines.push_back(e);
      ++c.loose_door_lines;
    } else {
      c.walls.push_back(e);
    }
  }
  return c;
}

void place_swings(const Classified& c, std::vector<PlacedInsert>& placed) {
  for (const CadDoorSwing& d : c.swings) {
    const Point2& a = d.hinge_m;
    const Point2& b = d.jamb_m;
    const Rect box{std::min(a.x(), b.x()), std::min(a.y(), b.y()), std::max(a.x(), b.x()), std::max(a.y(), b.y())};
    placed.push_back({nullptr, kDoorClass, true, box, d.handle,
                      std::string(d.double_door ? "double door swing" : "door swing") + " (arc handle " + d.handle +
                          ")"});
  }
}

void paint(CellPainter& painter, const CadEntity& e, double s, bool hairline) {
  for (const CadPath& path : e.paths) {
    CadPath m;
    m.reserve(path.size());
    for (const Point2& p : path) m.push_back(p * s);
    painter.line(m, hairline ? 0.0 : e.width * s);
  }
  for (const CadArea& area : e.areas) {
    std::vector<std::vector<Point2>> rings;
    for (const CadPath& ring : area) {
      rings.emplace_back();
      for (const Point2& p : ring) rings.back().push_back(p * s);
    }
    if (hairline) {
      for (auto& ring : rings) {
        if (!ring.empty()) ring.push_back(ring.front());
        painter.line(ring);
      }
    } else {
      painter.area(rings);
    }
  }
}

}  // namespace floorcue::cad_steps
