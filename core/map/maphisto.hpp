#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <string>

#include "core/common/diagnostic.hpp"
#include "core/map/occupancy_grid.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue {

// MAPhisto / hsmcl folders (FullMetalNicky/Maphisto, PRBonn/hsmcl `ncore/data/floor/<map>/`):
// the abstract semantic map of the paper (Sec. III-B) as the authors store it.
//
//   floor.config   JSON: `name` (the floor), `roomSeg` (label image file name), `map` (a copy of
//                  the map_server YAML plus `type: "GMap"`, image relative to the folder),
//                  `semantic.classes`, `semantic.categories`, `rooms[]` {`name`, `purpose`
//                  (category index), `id`, `objects[]` {`semLabel` (class index), `position`
//                  [x1, y1, x2, y2] in image pixels, `id`}}.
//   roomseg.png    8-bit label image, grid-sized: value = room index in `rooms[]` + 1, 0 = none.
//   <image>, <image stem>.yaml   the floor plan and its map_server YAML.
//   SemMaps/<class>.png          per-class masks (255 = object) that hsmcl's localizer reads
//                                (SemanticVisibility loads them with cv::imread(path, 0)).
//
// Pixel rectangles. `position` holds (column, row) pixel indices with a top-left origin, as
// Maphisto's editor records the mouse at press and release; both corners are INCLUSIVE: the
// object covers columns min(x1,x2)..max(x1,x2) and rows min(y1,y2)..max(y1,y2). In metres
// (map_server convention, OccupancyGrid::corner) that is the rectangle between pixel-corner
// lattice points (x1, y2 + 1) and (x2 + 1, y1):
//   x_min = ox + x1 res,  x_max = ox + (x2 + 1) res,
//   y_min = oy + (H - y2 - 1) res,  y_max = oy + (H - y1) res.
// Checked on the real JMap: objects against walls have the wall one pixel outside on every
// side (a whiteboard [427,381,450,389] has its wall in row 390, a storage [292,163,378,172] its
// wall in column 379, and rows y1 - 1 / columns x1 - 1 on the other sides), so both ends are
// inclusive. Maphisto's editor draws the same pixels (cv2.rectangle with two corner points).
// hsmcl's FloorMap::CreateSemMaps instead paints cv::Rect(x1, y1, x2 - x1, y2 - y1), one pixel
// less on the right and bottom (and nothing at all for an inverted rectangle); floorcue's masks
// cover the rectangle as drawn.
//
// Room names: MAPhisto writes "NotValid" for a room without a name; floorcue reads it as ""
// (unnamed) and writes "" back as "NotValid". A category index `purpose` of -1 (hsmcl's value
// for its background room) means no category, and a room without a category is written as -1.
//
// LiDAR obstacles (ObjectClass::lidar_obstacle): hsmcl's FloorMap paints the objects of the
// classes in its hard-coded `augmentedClasses = {9}` (class index 9, `storage` in the paper's
// class list) into the floor plan, padded by 3 px, before the distance transform; nothing in
// floor.config says so. floorcue writes its flags as `semantic.augmentedClasses`, the class
// indices under hsmcl's own name for the list (hsmcl ignores the key; reading it there is a
// one-line change). Import: `semantic.augmentedClasses` when present, otherwise what hsmcl
// does: class index 9 is a LiDAR obstacle, no other class. Export notes when the map's
// obstacle classes are not exactly index 9, since an unmodified hsmcl paints index 9 only.
//
// Objects: floorcue keeps one object per physical object; MAPhisto lists an object inside each
// room it is in (a door in both rooms it joins). Import merges identical rectangles of the same
// class into one object, export lists an object in every room whose roomseg pixels it overlaps
// and an object that overlaps no room in the nearest one (by pixel distance), since MAPhisto has
// no place for objects outside rooms.

inline constexpr const char* kMaphistoConfigName = "floor.config";
inline constexpr const char* kMaphistoRoomSegName = "roomseg.png";
inline constexpr const char* kMaphistoUnnamedRoom = "NotValid";
inline constexpr const char* kMaphistoRule = "IMPORT";
// The class index hsmcl's FloorMap paints into its map (augmentedClasses = {9}).
inline constexpr int kHsmclAugmentedClass = 9;

struct MaphistoImport {
  SemanticMap map;       // one level; floor plan image path absolute; map.path empty
  Diagnostics warnings;  // every defect found and how it was resolved (rule "IMPORT")
  // Room id -> JSON pointer of its entry in floor.config ("/rooms/<index>"). Ids may have been
  // repaired and the map's rooms are sorted by id, so the order alone does not tell.
  std::map<int, std::string> room_pointers;
};

// Imports a MAPhisto folder or its floor.config. Defects whose meaning is clear (inverted
// rectangles, duplicate ids, an object listed in two rooms, a map block that disagrees with the
// YAML next to it, roomseg labels without a room, rooms without roomseg pixels...) are resolved
// and reported as warnings located by file, line and JSON pointer. What cannot be understood
// (no floor.config, malformed JSON, a class or category index out of range, a missing image, a
// roomseg of the wrong size...) throws floorcue::Error naming the problem.
[[nodiscard]] MaphistoImport import_maphisto(const std::filesystem::path& path);

// True when `path` is a folder holding a floor.config, or a file named floor.config.
[[nodiscard]] bool is_maphisto_path(const std::filesystem::path& path);

// Writes level `level_index` of `map` as a MAPhisto folder in `dir` (created if needed; files
// written atomically): floor.config, roomseg.png, the floor plan image and its YAML, and
// SemMaps/<class>.png for every class. Returns notes about what the format cannot hold exactly
// (rectangles snapped to pixels, objects in no room...). Throws floorcue::Error when the level
// cannot be written (unknown class or category, more than 255 rooms, objects but no room...).
//
// import -> export -> import is lossless for everything the format holds: class and category
// names, level id, floor plan parameters, room ids, names, categories and regions that are one
// 4-connected piece of whole pixels without holes, object ids, classes and rectangles on whole
// pixels, LiDAR obstacle flags (semantic.augmentedClasses). Rectangles are quantized to whole
// pixels (each edge to the nearest pixel corner, at least one pixel wide). Class colours,
// thresholds and dynamic flags come back as default_class_for(name); map name, level name and
// metadata are not stored.
[[nodiscard]] Diagnostics export_maphisto(const SemanticMap& map, size_t level_index,
                                          const std::filesystem::path& dir);

// An inclusive pixel rectangle [x1, y1, x2, y2] (column, row; top-left origin).
using PixelRect = std::array<int, 4>;

// The world rectangle covered by the pixels of `px` (normalized first; see the header comment).
[[nodiscard]] Rect maphisto_pixels_to_world(const PixelRect& px, const OccupancyGrid& grid);
// The inclusive pixel rectangle whose pixel-corner edges are nearest to `rect` (normalized
// first), at least one pixel on each axis. Inverse of maphisto_pixels_to_world.
[[nodiscard]] PixelRect world_to_maphisto_pixels(const Rect& rect, const OccupancyGrid& grid);

}  // namespace floorcue
