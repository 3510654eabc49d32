#pragma once

#include <filesystem>

#include "core/cad/cad_import.hpp"

namespace floorcue {

// Re-imports the drawing a map was made from (docs/cad-import.md, "Re-importing"), keeping what
// the user made or changed since:
//   - objects the user added, and imported objects the user moved, resized or re-classed, stay
//     as they are; imported objects the user deleted stay deleted;
//   - the other imported objects are replaced by what the drawing now holds (an object keeps its id
//     when its block reference, by handle, is still there; new block references get new ids);
//   - each new room takes the id, category and (when the user renamed it) the name of the old
//     room it overlaps most (at least half of the union); rooms the user drew that match no new
//     room are kept; imported rooms that match none are dropped;
//   - the floor plan is replaced; classes, categories, other levels and metadata are kept.

struct CadReimportReport {
  int objects_kept = 0;     // the user's own or edited objects
  int objects_updated = 0;  // imported, replaced by the drawing's version (same id)
  int objects_added = 0;
  int objects_removed = 0;  // imported, gone from the drawing
  int rooms_matched = 0;
  int rooms_added = 0;
  int rooms_dropped = 0;
  int rooms_kept = 0;       // the user's rooms matching no new room
};

struct CadReimportResult {
  CadImportResult import;  // import.map is the merged map (path as the old map's)
  CadReimportReport report;
};

// The options recorded in the map (or the defaults when it has none) with map_path = map.path,
// the level and floor plan image name of the recorded level: what a re-import starts from.
[[nodiscard]] CadImportOptions recorded_import_options(const SemanticMap& map);

// Reads `drawing` (the recorded one when empty) and merges it into a copy of `map`.
// floorcue::Error when the map has no drawing record and no `drawing` is given, when the
// recorded level is missing, or when the drawing cannot be imported.
[[nodiscard]] CadReimportResult reimport_cad(const SemanticMap& map, const std::filesystem::path& drawing,
                                             const CadImportOptions& options);

}  // namespace floorcue
