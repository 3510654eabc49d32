#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/cad/cad_blocks.hpp"
#include "core/cad/cad_doors.hpp"
#include "core/cad/cad_drawing.hpp"
#include "core/cad/cad_layers.hpp"
#include "core/cad/cad_source.hpp"
#include "core/cad/cad_units.hpp"
#include "core/common/diagnostic.hpp"
#include "core/map/room_segmentation.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue {

// A new semantic map from a CAD drawing (docs/cad-import.md): the walls rasterized as the floor
// plan, rooms segmented with the doors closed and named from the drawing's labels, door objects in
// their wall openings, fixture objects from block references.

struct CadImportOptions {
  double resolution_m_per_px = 0.05;  // floor plan cell size (the paper's maps use 0.05 m)
  CadUnits units = CadUnits::kAuto;   // kAuto: the drawing's $INSUNITS (see cad_units.hpp)
  CadLayerPatterns layers;            // which layers hold walls, doors, labels; which to ignore
  // When `layers` finds no walls, or walls that enclose no free space, guess the roles from the
  // layers' names and contents instead (cad_layers.hpp) and say so. Off when a layer flag
  // (--wall-layers, --door-layers, --label-layers) was given: flags override guesses.
  bool guess_layers = true;
  DoorSwingOptions door_swings;       // doors drawn as an arc and a leaf, without a block
  std::vector<std::string> door_blocks{"*DOOR*"};  // block names that are doors on any layer
  std::vector<BlockClassRule> block_classes;        // fixture blocks -> object classes
  double margin_m = 1.0;              // unknown space around the walls' extent
  double cavity_max_width_m = 0.4;    // free pockets narrower than this become wall (cad_floor.hpp)
  // Rooms: the project's automatic segmentation (core/map/room_segmentation.hpp) of the free
  // space with the door openings closed, so that every door separates two rooms.
  RoomSegmentationConfig rooms;
  double label_reach_m = 0.3;         // a label this close to a room names it (on a wall line)
  DoorGapOptions door_gap;            // how door openings are found
  int64_t max_cells = 100'000'000;    // refuse bigger floor plans (wrong units, stray geometry)
  std::string level_id = "0";
  std::string image;  // floor plan image file name, relative to the map; "" = "<drawing stem>.png"
  // Where the map will be saved: the drawing's path is recorded relative to its folder
  // (cad_source.hpp); "" records it absolute.
  std::filesystem::path map_path;
};

// Counts of what the import made, for reports.
struct CadImportSummary {
  std::string units;           // the unit used, e.g. "mm"
  std::string units_source;    // "$INSUNITS", "--units"...
  int wall_entities = 0;
  int label_count = 0;
  int doors = 0;               // door blocks and door swings
  int door_swings = 0;         // of those, drawn without a block (a double door counts once)
  int doors_not_in_gap = 0;    // placed at their block outline
  int fixtures = 0;
  int cavity_cells = 0;
  int rooms = 0;
  int named_rooms = 0;
  int rooms_with_area = 0;     // rooms whose label states an area (kept in the source record)
  int not_name_labels = 0;     // labels that are only a number or a dimension
  bool layers_guessed = false; // the roles came from cad_layers.hpp, not from the patterns
};

struct CadImportResult {
  SemanticMap map;       // one level; floor plan grid filled, image not written; map.path empty
  Diagnostics warnings;  // rule "CAD"
  CadImportSummary summary;
  cv::Mat doors_mask;    // CV_8U, grid-sized, 255 = a door opening (for previews)
  // What the import made and how (rooms, objects, units, options); new_map_from_cad adds the
  // drawing file's path and hash and writes it to map.metadata.
  CadSourceRecord source;
};

// Imports an already read drawing (no file access: tests build drawings by hand). The source
// record (cad_source.hpp) is not written. floorcue::Error when the drawing has no walls, no units,
// or would make a floor plan larger than options.max_cells.
[[nodiscard]] CadImportResult import_cad_drawing(const CadDrawing& drawing, const CadImportOptions& options);

// Reads `drawing_path` (cad_reader.hpp), imports it and records the source drawing in
// map.metadata (relative path, SHA-256, the options used, what the import made).
[[nodiscard]] CadImportResult new_map_from_cad(const std::filesystem::path& drawing_path,
                                               const CadImportOptions& options = {});

// Writes the floor plan image of every level that has a grid (next to the map, as
// floor_plan.image names it) and then the map itself, each atomically; sets map.path. Throws
// floorcue::Error, writing nothing, when an image is not inside the map's folder (absolute, or
// up with "..").
void save_map_and_floor_plans(SemanticMap& map, const std::filesystem::path& map_path);

}  // namespace floorcue
