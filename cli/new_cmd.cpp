#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cli/cad_cmd.hpp"
#include "cli/commands.hpp"
#include "cli/room_segmentation_options.hpp"
#include "core/common/error.hpp"
#include "core/map/map_server.hpp"
#include "core/map/native_format.hpp"
#include "core/map/room_segmentation.hpp"

namespace floorcue::cli {

namespace {

namespace fs = std::filesystem;

struct NewOptions {
  std::string floor_plan;
  std::string out;
  double resolution_m_per_px = 0.0;  // 0 = not given
  std::vector<double> origin_m;
  bool force = false;
  RoomSegmentationConfig config;
  CadOptionFlags cad;   // a drawing: --units, the layer and block flags
  std::string preview;  // a drawing: also render the new map
};

bool is_yaml(const fs::path& p) {
  const std::string ext = p.extension().string();
  return ext == ".yaml" || ext == ".yml";
}

// The map_server parameters and the image file they describe.
std::pair<MapServerParams, fs::path> floor_plan_source(const NewOptions& o) {
  if (is_yaml(o.floor_plan)) {
    if (o.resolution_m_per_px > 0.0 || !o.origin_m.empty()) {
      throw Error("--resolution and --origin are for a bare image; a map_server YAML brings its own",
                  {o.floor_plan});
    }
    MapServerParams p = load_map_server_yaml(o.floor_plan);
    const fs::path image =
        fs::path(p.image).is_absolute() ? fs::path(p.image) : fs::path(o.floor_plan).parent_path() / p.image;
    return {p, image};
  }
  if (o.resolution_m_per_px <= 0.0) {
    throw Error("a bare image needs --resolution (metres per pixel), or pass a map_server YAML",
                {o.floor_plan});
  }
  MapServerParams p;
  p.resolution_m_per_px = o.resolution_m_per_px;
  if (!o.origin_m.empty()) {
    p.origin_x_m = o.origin_m[0];
    p.origin_y_m = o.origin_m[1];
  }
  p.image = fs::path(o.floor_plan).filename().string();
  validate_map_server_params(p, "--resolution/--origin");
  return {p, o.floor_plan};
}

// "office.floorcue.json" -> "office".
std::string map_name(const fs::path& out) {
  std::string name = out.filename().string();
  const std::string suffix = ".floorcue.json";
  if (name.size() > suffix.size() && name.ends_with(suffix))
    return name.substr(0, name.size() - suffix.size());
  return out.stem().string();
}

// `new PLAN.dxf` is `cad import PLAN.dxf` with the room segmentation flags of `new`.
int run_new_from_drawing(const NewOptions& o) {
  if (!o.origin_m.empty()) {
    throw Error("--origin is for a bare image; a drawing keeps its own coordinates (docs/cad-import.md)",
                {o.floor_plan});
  }
  CadOptionFlags flags = o.cad;
  if (o.resolution_m_per_px > 0.0) flags.resolution_m_per_px = o.resolution_m_per_px;
  CadImportOptions base;
  base.rooms = o.config;
  return run_new_from_cad(o.floor_plan, o.out, o.force, flags, o.preview, base);
}

int run_new(const NewOptions& o) {
  if (is_cad_drawing_path(o.floor_plan)) return run_new_from_drawing(o);
  if (!o.preview.empty() || o.cad != CadOptionFlags{}) {
    throw Error("--preview, --units and the layer and block flags are for a CAD drawing (.dxf, .dwg, .svg)",
                {o.floor_plan});
  }
  if (fs::exists(o.out) && !o.force) {
    throw Error("already exists; pass --force to replace it", {o.out});
  }
  const auto [params, image] = floor_plan_source(o);
  SemanticMap map;
  map.name = map_name(o.out);
  map.classes = default_classes();
  map.categories = default_categories();
  Level level;
  level.id = "0";
  level.floor_plan.params = params;
  // Referenced, not copied: relative to the folder the map is written to.
  level.floor_plan.image =
      fs::relative(fs::absolute(image), fs::absolute(o.out).parent_path()).generic_string();
  level.floor_plan.grid = load_occupancy_grid(image, params);
  map.levels.push_back(std::move(level));
  Diagnostics warnings;
  const std::vector<size_t> rooms = resegment_rooms(map, o.config, &warnings);
  print_segmentation_warnings(warnings, map, image.string(), std::cerr);
  save_semantic_map(map, o.out);
  const OccupancyGrid& g = map.levels[0].floor_plan.grid;
  std::cout << o.out << ": 1 level (" << g.width_px() << " x " << g.height_px() << " px at "
            << params.resolution_m_per_px << " m/px, floor plan " << map.levels[0].floor_plan.image << "), "
            << rooms[0] << " rooms segmented automatically, " << map.classes.size() << " classes, "
            << map.categories.size() << " categories\n";
  return kExitOk;
}

void register_new(CLI::App& app, Runner& run) {
  auto o = std::make_shared<NewOptions>();
  CLI::App* sub = app.add_subcommand(
      "new",
      "Create a map from a bare floor plan: one level, rooms segmented automatically "
      "(docs/room-segmentation.md), the paper's default classes and room categories. The floor plan "
      "image is referenced by a path relative to the output file's folder, not copied. A CAD drawing "
      "(.dxf, .dwg, .svg) is imported as by `floorcue cad import` (docs/cad-import.md)");
  sub->add_option("floor_plan", o->floor_plan,
                  "A map_server YAML (FLOORPLAN.yaml), an image (PNG, PGM, ...) with --resolution, or a "
                  "CAD drawing (PLAN.dxf, .dwg, .svg)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("-o,--output", o->out, "The map to write (NAME.floorcue.json)")->required();
  sub->add_option("--resolution", o->resolution_m_per_px,
                  "Metres per pixel of a bare image; a drawing's floor plan cell size (default 0.05)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--origin", o->origin_m,
                  "World position X,Y (metres) of the image's lower-left corner, default 0,0")
      ->delimiter(',')
      ->expected(2);
  sub->add_flag("--force", o->force, "Replace the output file if it exists");
  add_room_segmentation_options(sub, o->config);
  add_cad_drawing_flags(*sub, o->cad);
  sub->add_option("--preview", o->preview, "A drawing: also render the new map to this PNG (floorcue render)");
  sub->callback([o, &run] { run = [o] { return run_new(*o); }; });
}

}  // namespace

FLOORCUE_COMMAND(5, register_new);

}  // namespace floorcue::cli
