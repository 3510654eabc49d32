#include "core/cad/cad_import.hpp"

#include <algorithm>

#include "core/cad/cad_import_steps.hpp"
#include "core/cad/cad_options.hpp"
#include "core/cad/cad_reader.hpp"
#include "core/common/error.hpp"
#include "core/map/map_server.hpp"
#include "core/map/native_format.hpp"

namespace floorcue {

using namespace cad_steps;

namespace {

[[noreturn]] void throw_no_walls(const CadDrawing& drawing, const CadImportOptions& o) {
  std::string layers;
  for (const CadLayerInfo& l : drawing.layers) {
    layers += (layers.empty() ? "" : ", ") + l.name + " (" + std::to_string(l.total()) + ")";
  }
  std::string patterns;
  for (const std::string& p : o.layers.walls) patterns += (patterns.empty() ? "" : ",") + p;
  throw Error("no walls: no linework on a layer matching --wall-layers " + patterns +
                  (layers.empty() ? "; the drawing is empty" : "; its layers: " + layers) +
                  " (`floorcue cad layers` lists them)",
              {drawing.path.string()});
}

void check_options(const CadImportOptions& o) {
  if (!(o.resolution_m_per_px > 0.0) || o.resolution_m_per_px > 10.0) {
    throw Error("--resolution must be in (0, 10] m per cell, got " + std::to_string(o.resolution_m_per_px));
  }
  if (!(o.margin_m >= 0.0)) throw Error("the margin must not be negative");
}

Rect wall_extent(const Classified& c, const std::vector<PlacedInsert>& placed, double s) {
  Rect extent{1, 1, -1, -1};
  for (const CadEntity* e : c.walls) {
    const double half_m = e->width * s / 2.0;  // a wide polyline reaches beyond its centre line
    Rect box = scaled(bounding_box(*e), s);
    box = {box.x_min_m - half_m, box.y_min_m - half_m, box.x_max_m + half_m, box.y_max_m + half_m};
    extent = united(extent, box);
  }
  for (const PlacedInsert& p : placed) {
    if (p.door) extent = united(extent, p.box_m);
  }
  return extent;
}

void note_oddities(const Rect& extent, const Classified& c, CadImportResult& result) {
  const double span = std::max(extent.width_m(), extent.height_m());
  if (span > 2000.0 || span < 2.0) {
    result.warnings.push_back(finding("the walls span " + std::to_string(extent.width_m()) + " x " +
                                      std::to_string(extent.height_m()) + " m taking the drawing unit as " +
                                      result.summary.units + ": is that right? (--units)"));
  }
  if (c.loose_door_lines > 0) {
    result.warnings.push_back(finding(std::to_string(c.loose_door_lines) +
                                          " entities on door layers are neither block references nor door swings: "
                                          "their openings stay free, but no door objects are made for them",
                                      Severity::kInfo));
  }
  if (c.not_names > 0) {
    result.warnings.push_back(finding(std::to_string(c.not_names) +
                                          " labels are only numbers or dimensions (room numbers, \"4000\"): they "
                                          "name no room",
                                      Severity::kInfo));
  }
}

std::string joined_layers(const std::vector<CadLayerGuess>& guesses, CadLayerRole role, bool doors_too = false) {
  std::string out;
  for (const CadLayerGuess& g : guesses) {
    if (g.role == role || (doors_too && g.doors_too)) out += (out.empty() ? "" : ", ") + g.layer;
  }
  return out.empty() ? "none" : out;
}

Diagnostic guess_note(const std::string& why, const std::vector<CadLayerGuess>& guesses) {
  return finding(why + ": the layer roles are guessed from the layers' names and contents: walls on " +
                     joined_layers(guesses, CadLayerRole::kWall) + "; doors on " +
                     joined_layers(guesses, CadLayerRole::kDoor, true) + "; labels on " +
                     joined_layers(guesses, CadLayerRole::kLabel) +
                     " (`floorcue cad layers` says why; --wall-layers, --door-layers, --label-layers override)",
                 Severity::kInfo);
}

std::string wall_patterns(const CadImportOptions& o) {
  std::string patterns;
  for (const std::string& p : o.layers.walls) patterns += (patterns.empty() ? "" : ",") + p;
  return patterns;
}

// The import with `o.layers` as they are.
CadImportResult import_with_layers(const CadDrawing& drawing, const CadImportOptions& o) {
  CadImportResult result;
  const ResolvedUnits units = resolve_units(drawing.insunits, o.units, drawing.path.string());
  const double s = metres_per_unit(units.units);
  if (!units.warning.empty()) result.warnings.push_back(finding(units.warning));
  for (const std::string& note : drawing.notes) result.warnings.push_back(finding(note, Severity::kInfo));
  result.summary.units = to_string(units.units);
  result.summary.units_source = units.source;

  std::vector<PlacedInsert> placed = place_inserts(drawing, o, s, result.warnings);
  const Classified c = classify(drawing, o, placed, s);
  if (c.walls.empty()) throw_no_walls(drawing, o);
  place_swings(c, placed);
  result.summary.door_swings = static_cast<int>(c.swings.size());
  result.summary.not_name_labels = c.not_names;
  const Rect extent = wall_extent(c, placed, s);
  note_oddities(extent, c, result);

  const OccupancyGrid frame = make_cad_frame(extent, o.resolution_m_per_px, o.margin_m, o.max_cells);
  cv::Mat walls;
  CellPainter wall_painter(frame, walls);
  for (const CadEntity* e : c.walls) paint(wall_painter, *e, s, false);
  result.summary.wall_entities = static_cast<int>(c.walls.size());
  result.summary.label_count = static_cast<int>(c.labels.size());

  result.map.name = drawing.path.stem().string();
  result.map.classes = default_classes();
  result.map.categories = default_categories();
  result.map.levels.emplace_back();
  Level& level = result.map.levels.back();
  level.id = o.level_id;
  level.floor_plan.grid = frame;
  level.floor_plan.image = o.image.empty() ? result.map.name + ".png" : o.image;
  level.floor_plan.params.image = level.floor_plan.image;
  level.floor_plan.params.resolution_m_per_px = frame.resolution_m_per_px();
  level.floor_plan.params.origin_x_m = frame.origin_m().x();
  level.floor_plan.params.origin_y_m = frame.origin_m().y();
  finish_import(o, placed, c, walls, s, result);

  result.source.format = drawing.format;
  result.source.level = o.level_id;
  result.source.units = result.summary.units;
  result.source.metres_per_unit = s;
  result.source.options = to_json(o);
  return result;
}

}  // namespace

CadImportResult import_cad_drawing(const CadDrawing& drawing, const CadImportOptions& o) {
  check_options(o);
  if (!o.guess_layers) return import_with_layers(drawing, o);
  const double s = metres_per_unit(resolve_units(drawing.insunits, o.units, drawing.path.string()).units);
  const std::vector<CadLayerGuess> guesses = guess_layer_roles(drawing, s, o.layers, o.door_swings);
  CadImportOptions guessed = o;
  guessed.layers = patterns_from_guesses(guesses, o.layers);
  const auto use_guess = [&](CadImportResult r, const std::string& why) {
    r.summary.layers_guessed = true;
    r.warnings.insert(r.warnings.begin(), guess_note(why, guesses));
    r.source.options = to_json(o);  // the options as given: a re-import guesses again
    return r;
  };
  if (!patterns_find_walls(drawing, o.layers)) {
    if (!patterns_find_walls(drawing, guessed.layers)) throw_no_walls(drawing, o);
    return use_guess(import_with_layers(drawing, guessed),
                     "no linework on a layer matching the wall layers " + wall_patterns(o));
  }
  CadImportResult result = import_with_layers(drawing, o);
  if (result.summary.rooms > 0 || guessed.layers.walls.empty()) return result;
  // The named layers hold walls, but they enclose nothing ("Doors/Windows" matches *WINDOW*).
  try {
    CadImportResult alternative = import_with_layers(drawing, guessed);
    if (alternative.summary.rooms > 0) {
      return use_guess(std::move(alternative), "the walls on layers matching " + wall_patterns(o) +
                                                   " enclose no room");
    }
  } catch (const Error&) {
    // The guess is no better; the import as the patterns say stands, with its warnings.
  }
  return result;
}

CadImportResult new_map_from_cad(const std::filesystem::path& drawing_path, const CadImportOptions& options) {
  const CadDrawing drawing = read_cad_drawing(drawing_path);
  CadImportResult result = import_cad_drawing(drawing, options);
  describe_drawing_file(result.source, drawing_path, options.map_path);
  write_cad_source(result.map, result.source);
  return result;
}

void save_map_and_floor_plans(SemanticMap& map, const std::filesystem::path& map_path) {
  const std::filesystem::path dir = map_path.has_parent_path() ? map_path.parent_path() : ".";
  // The image names come from the map (`cad reimport` keeps the one it has): written only inside
  // the map's folder, which the user named, never where a map someone sent names (issue 23).
  for (const Level& level : map.levels) {
    if (level.floor_plan.grid.empty() || level.floor_plan.image.empty()) continue;
    const std::filesystem::path image = std::filesystem::path(level.floor_plan.image).lexically_normal();
    if (image.is_absolute() || image.has_root_name() || image.empty() || *image.begin() == "..") {
      throw Error("level " + level.id + "'s floor plan image " + level.floor_plan.image +
                      " is not inside the map's folder; floorcue writes a floor plan only there (name one "
                      "beside the map)",
                  {map_path.string()});
    }
  }
  for (const Level& level : map.levels) {
    if (level.floor_plan.grid.empty() || level.floor_plan.image.empty()) continue;
    save_occupancy_image(level.floor_plan.grid,
                         dir / std::filesystem::path(level.floor_plan.image).lexically_normal());
  }
  save_semantic_map(map, map_path);
}

}  // namespace floorcue
