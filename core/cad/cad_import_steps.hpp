#pragma once

// The steps of import_cad_drawing (cad_import.hpp), internal to core/cad/.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/cad/cad_import.hpp"
#include "core/cad/cad_raster.hpp"
#include "core/cad/cad_rooms.hpp"

namespace floorcue::cad_steps {

inline constexpr const char* kRule = "CAD";
inline constexpr const char* kDoorClass = "door";

[[nodiscard]] Diagnostic finding(std::string message, Severity severity = Severity::kWarning);
[[nodiscard]] bool is_linework(CadEntityType type);
[[nodiscard]] Rect scaled(const Rect& r, double s);
[[nodiscard]] Rect united(const Rect& a, const Rect& b);  // either may be invalid (empty)

// A block reference that becomes an object: a door, or a fixture of a mapped class; or a door
// swing drawn without a block (insert = nullptr).
struct PlacedInsert {
  const CadInsert* insert = nullptr;
  std::string class_name;
  bool door = false;
  Rect box_m;          // outline of its linework, metres (a swing: its opening, hinge to jamb)
  std::string handle;  // the block reference's handle (a swing: its arc's)
  std::string what;    // for messages: "door block 'DOOR-900'", "door swing"
};

// Doors: block references on door layers (also those that are wall layers too, "Doors/Windows"),
// or named like a door, or mapped to "door"; fixtures: block references whose name a block class
// rule matches. Ignored layers give nothing.
[[nodiscard]] std::vector<PlacedInsert> place_inserts(const CadDrawing& drawing, const CadImportOptions& o,
                                                      double s, Diagnostics& warnings);

struct Classified {
  std::vector<const CadEntity*> walls;
  std::vector<const CadEntity*> door_lines;  // door-layer, door-swing and object-block linework
  std::vector<CadLabel> labels;              // metres; names and areas (CadLabel::area_m2)
  std::vector<CadDoorSwing> swings;          // doors drawn without blocks (metres)
  int loose_door_lines = 0;                  // door-layer linework outside block references and swings
  int not_names = 0;                         // labels that are only numbers or dimensions
};

// Sorts the drawing's entities by what they are for, entity by entity: on a wall or label layer
// TEXT and MTEXT are labels (an area is kept, numbers dropped); linework on wall layers is wall
// unless it is a door swing (cad_doors.hpp); the pieces of object blocks are never walls.
[[nodiscard]] Classified classify(const CadDrawing& drawing, const CadImportOptions& o,
                                  const std::vector<PlacedInsert>& placed, double s);

// The door objects of the swings (appended to `placed`): the opening from hinge to jamb.
void place_swings(const Classified& c, std::vector<PlacedInsert>& placed);

// Paints an entity's linework (with its width) and areas; `hairline` paints areas as outlines
// and lines without width.
void paint(CellPainter& painter, const CadEntity& e, double s, bool hairline);

// From the wall mask to the finished map in result.map.levels[0]: door openings, inside and
// outside, cavities, the floor plan, rooms and their names, objects.
void finish_import(const CadImportOptions& o, const std::vector<PlacedInsert>& placed, const Classified& c,
                   cv::Mat& walls, double s, CadImportResult& result);

}  // namespace floorcue::cad_steps
