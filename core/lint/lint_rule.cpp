#include "core/lint/lint_rule.hpp"

#include <algorithm>
#include <array>
#include <cctype>

namespace floorcue {

namespace {

using S = Severity;

// The catalog. Ids are grouped by what they look at: FC1xx the file and its references,
// FC2xx object rectangles against the floor plan, FC3xx rooms, FC4xx classes, FC5xx the
// MAPhisto import, FC6xx what the localizer can tell apart. docs/lint-rules.md mirrors it.
constexpr std::array kRules = {
    LintRule{"FC100", "json-syntax", S::kError, "The file is not valid JSON.",
             "The file could not be parsed as JSON (or has a duplicate key). Nothing else can be\n"
             "checked until it parses. Fix the text at the line and column given."},
    LintRule{"FC101", "schema-violation", S::kError, "The file breaks schemas/semantic-map.schema.json.",
             "The document does not match the semantic map schema (a missing key, a wrong type, a\n"
             "value out of range, an unknown key). Every violation is listed with its JSON pointer\n"
             "and line; the map cannot be loaded, so no other rule runs on this file."},
    LintRule{"FC102", "unknown-class", S::kError, "An object's class is not in the class list.",
             "The object names a class that `classes` does not define. The localizer has no\n"
             "confidence threshold or visibility map for it, and detections can never match it.\n"
             "Add the class or fix the object's class name."},
    LintRule{"FC103", "unknown-category", S::kError, "A room's category is not in the category list.",
             "The room names a category that `categories` does not define, so the room-category\n"
             "initialisation (paper Sec. III-F) can never draw it. Add the category or fix the room."},
    LintRule{"FC104", "duplicate-id", S::kError, "Two rooms or two objects share an id.",
             "Room ids and object ids are stable references (the editor's undo commands, findings,\n"
             "exported masks) and must be unique across the whole map. Give one of them a new id."},
    LintRule{"FC105", "duplicate-name", S::kError, "A class, category or level id is defined twice.",
             "Class names, categories and level ids are looked up by name; a second definition is\n"
             "ambiguous (which colour, which threshold?). Remove or rename one."},
    LintRule{"FC106", "floor-plan-unreadable", S::kError, "A level's floor plan image cannot be loaded.",
             "The image the level references is missing or not an image. Rules that need the\n"
             "floor plan are skipped for that level."},
    LintRule{"FC201", "inverted-rectangle", S::kError, "An object rectangle has min > max.",
             "The rectangle is stored with x_min > x_max or y_min > y_max (MAPhisto stores boxes as\n"
             "dragged). The paper's reference implementation builds a negative-size box from it and\n"
             "the object silently disappears. Swap the coordinates (`floorcue fmt` does not)."},
    LintRule{"FC202", "degenerate-rectangle", S::kError, "An object rectangle has zero width or height.",
             "A rectangle with no area (or a non-finite coordinate) covers no cell, so it is never\n"
             "visible. Draw the object's real extent."},
    LintRule{"FC203", "object-outside-floor-plan", S::kError,
             "An object rectangle extends past the floor plan image.",
             "Part of the rectangle lies outside the level's floor plan, where no cell exists and\n"
             "the visibility map is undefined. Move it onto the floor plan."},
    LintRule{"FC204", "object-in-solid-space", S::kError,
             "An object lies in occupied/unknown space with no free cell next to it.",
             "Every cell under the rectangle and around it is occupied or unknown, so no ray from\n"
             "free space can reach it (paper Sec. III-D). Usually the object was drawn in the wrong\n"
             "place or on the wrong level."},
    LintRule{"FC205", "object-never-visible", S::kWarning,
             "No position the robot can take has a line of sight to the object.",
             "Rays are cast from the object through free cells; none reaches a cell where the\n"
             "robot fits (free cells at least robot_width_m / 2 from any obstacle), within\n"
             "visibility_max_range_m when set. The robot can never observe it, so it is no cue."},
    LintRule{"FC206", "obstacle-closes-door", S::kWarning, "A LiDAR obstacle object closes a door gap.",
             "Objects of lidar_obstacle classes are painted into the floor plan, grown by\n"
             "lidar_obstacle_margin_m, before the beam-end model's distance transform (paper\n"
             "Sec. III-C; the paper's code does this for storage). This one covers the middle of a\n"
             "door's rectangle (door_classes), or leaves no cell in it where the robot fits\n"
             "(robot_width_m) although there was one before. The LiDAR then expects a cabinet where\n"
             "the robot drives through. Move or shrink the rectangle, or clear the class's\n"
             "lidar_obstacle flag if the LiDAR does not see it."},
    LintRule{"FC301", "room-invalid-region", S::kError,
             "A room region has fewer than 3 vertices, no area, or crosses itself.",
             "Room membership, category initialisation and every room rule need a simple polygon.\n"
             "Redraw the region (or segment it again with `floorcue rooms segment`)."},
    LintRule{"FC302", "room-unnamed", S::kWarning, "A room has no name.",
             "Names correspond to door signs (paper Sec. III-B) and make findings, logs and the\n"
             "editor readable. Give the room a name."},
    LintRule{"FC303", "room-without-category", S::kWarning, "A room has no category.",
             "Without a category the room can never be chosen by the room-category start (paper\n"
             "Sec. III-F). Assign one of the map's categories."},
    LintRule{"FC304", "room-without-free-space", S::kError, "A room's region covers no free cell.",
             "The robot can never be inside the room: the region was drawn over walls or unknown\n"
             "space, or on the wrong level."},
    LintRule{"FC305", "rooms-overlap", S::kWarning, "Two room regions overlap.",
             "A cell must belong to at most one room, or room membership and the category start\n"
             "become arbitrary. Overlaps smaller than room_overlap_tolerance_m2 are ignored."},
    LintRule{"FC306", "free-space-outside-rooms", S::kWarning, "Free space that no room covers.",
             "A connected free area of at least uncovered_free_min_area_m2 lies in no room. The\n"
             "category start never places particles there; if the robot can be there, add a room;\n"
             "if it cannot, mark the area unknown or occupied in the floor plan."},
    LintRule{"FC307", "room-unreachable", S::kWarning,
             "The robot cannot drive from a room to any other room.",
             "Cells where the robot fits (free and at least robot_width_m / 2 from obstacles) are\n"
             "grouped into connected areas; a room whose areas touch no other room has no door gap\n"
             "wide enough. Check the door gaps in the floor plan or robot_width_m."},
    LintRule{"FC308", "object-outside-rooms", S::kWarning, "An object lies in no room.",
             "The rectangle, grown by room_margin_m, touches no room region, so the object counts\n"
             "for no room's content (ambiguity check, room classifier). Usually a room is missing\n"
             "or the object is misplaced."},
    LintRule{"FC309", "object-in-several-rooms", S::kWarning,
             "An object (other than a door) overlaps several rooms.",
             "At least two rooms each hold multi_room_min_share of the rectangle. Doors may straddle\n"
             "two rooms (straddling_classes); other objects belong to one room. Shrink or move it."},
    LintRule{"FC310", "obstacle-cuts-off-room", S::kWarning,
             "With the LiDAR obstacle objects painted, the robot cannot reach a room.",
             "As FC307, but on the floor plan with the objects of lidar_obstacle classes painted in\n"
             "(grown by lidar_obstacle_margin_m), as the beam-end model sees it: a room the robot\n"
             "reaches from another one without them is cut off with them (or has no place left\n"
             "where the robot fits). The objects in the room are named. Their rectangles are\n"
             "probably drawn too large or across a passage; fix them, or clear the class's\n"
             "lidar_obstacle flag."},
    LintRule{"FC401", "dynamic-class-object", S::kWarning, "An object of a dynamic class is in the map.",
             "Dynamic classes (people, chairs, cardboard by default, and every class marked\n"
             "dynamic) move; the paper excludes them from the semantic map and uses their\n"
             "detections only to mask LiDAR beams (Sec. III-E). Remove the object."},
    LintRule{"FC402", "class-without-threshold", S::kWarning, "A class has no confidence threshold.",
             "Detections below the class's threshold tau are ignored (Sec. III-D); without one the\n"
             "localizer must guess. Set confidence_threshold (the paper's code uses 0.5 to 0.8)."},
    LintRule{"FC500", "import-failed", S::kError, "A MAPhisto folder cannot be imported.",
             "The importer could not make sense of the folder (no floor.config, malformed JSON, a\n"
             "class or category index out of range, a missing image, a roomseg of the wrong size).\n"
             "Nothing else can be checked; fix what the message names."},
    LintRule{"FC501", "import-map-block-mismatch", S::kWarning,
             "The MAPhisto map block disagrees with its map_server YAML.",
             "floor.config's `map` block and the YAML next to it give different parameters; the\n"
             "import used one of them. Make them agree so that hsmcl and floorcue use the same frame."},
    LintRule{"FC502", "import-unused-room-label", S::kWarning, "roomseg.png has a label value with no room.",
             "Pixels carry a room label (index + 1) that no room in floor.config has; those pixels\n"
             "belong to no room after the import. Add the room or repaint the label image."},
    LintRule{"FC503", "import-warning", S::kWarning, "Any other defect the MAPhisto import reported.",
             "The importer carried on where the meaning was clear (e.g. an inverted rectangle, a\n"
             "door listed in two rooms, an id used twice) and reported the defect; see the message."},
    LintRule{"FC601", "ambiguous-rooms", S::kWarning,
             "Rooms the localizer cannot tell apart: congruent and with the same objects.",
             "The rooms' free space is congruent (same shape up to rotation, translation and, by\n"
             "default, mirroring: wall cells within ambiguity.geometry_tolerance_m of each other)\n"
             "AND their static objects match class by class after the same transform (every pair\n"
             "of rectangles within ambiguity.semantic_tolerance_m, 1.25 m: how far the paper's\n"
             "hand-made rectangles were off). LiDAR sees the same walls and the cameras the same\n"
             "objects in the same directions, so particles in each twin survive alike (paper\n"
             "Fig. 1). Break the tie by adding an object of a distinct class to all but one of\n"
             "them, or by placing objects so that the layouts differ by more than the tolerance.\n"
             "See docs/lint-rules.md for the exact test."},
    LintRule{"FC701", "signs-same-text", S::kWarning, "Two signs with the same text in different rooms.",
             "Reading a sign tells the robot where it is only if the text is on one sign, or on\n"
             "signs of one room (tmcl re-seeds particles wherever a read text can be read from, and\n"
             "the text likelihood weighs them alike). Signs that name different rooms with the same\n"
             "text (or two rooms with one name) make a reading ambiguous. Give the rooms distinct\n"
             "names, or a sign its own `text`."},
    LintRule{"FC702", "room-without-sign", S::kWarning, "A named room has no sign, on a level that has signs.",
             "Each room's name 'corresponds to a text sign' (paper Sec. III-B); on a level that has\n"
             "signs, a named room without one (corridors excepted) cannot be found by reading. Run\n"
             "`floorcue signs place` or place one in the editor. Levels without any sign are not\n"
             "checked: the map does not use signs."},
    LintRule{"FC703", "sign-not-on-wall", S::kWarning, "A sign is not on a wall.",
             "A sign hangs on a wall and faces the free space it is read from: the cell just behind\n"
             "it (against its facing) must be occupied and the cell just in front free. Otherwise\n"
             "its position or facing is wrong, and where it can be read from is wrong with it."},
    LintRule{"FC704", "sign-unreadable", S::kWarning, "A sign cannot be read from any free cell.",
             "No free cell lies within the reading distance (0.5 to 4 m) and angle (60 degrees off its\n"
             "facing) of the sign with a clear line of sight: it faces a wall, or is boxed in. The\n"
             "robot never reads it. Check its position and facing."},
    LintRule{"FC705", "sign-without-text", S::kError, "A sign has no text and names no room with a name.",
             "A sign shows its own `text`, or else the name of the room it names (`room`). This one\n"
             "has neither: no text, and its room is missing or unnamed. Give it a text or a room."},
};

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

}  // namespace

std::span<const LintRule> lint_rules() { return kRules; }

const LintRule* find_lint_rule(std::string_view id_or_name) {
  for (const LintRule& r : kRules) {
    if (iequals(r.id, id_or_name) || r.name == id_or_name) return &r;
  }
  return nullptr;
}

}  // namespace floorcue
