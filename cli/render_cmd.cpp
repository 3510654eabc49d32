#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/map_input.hpp"
#include "core/render/map_render.hpp"
#include "core/render/png.hpp"

namespace floorcue::cli {

namespace {

struct RenderCmdOptions {
  std::string map;
  std::string out;
  std::string level;
  int scale = RenderOptions{}.scale;
  bool no_legend = false;
};

int run_render(const RenderCmdOptions& o) {
  const LoadedMap loaded = load_map_input(o.map);
  print_import_warnings(loaded, std::cerr);
  refuse_to_overwrite_floor_plans(o.out, loaded.map, "-o");
  const Level& level = find_level(loaded.map, o.level);
  RenderOptions options;
  options.scale = o.scale;
  options.legend = !o.no_legend;
  write_png(o.out, render_map(loaded.map, level, options));
  std::cout << o.out << "\n";
  return kExitOk;
}

void register_render(CLI::App& app, Runner& run) {
  auto o = std::make_shared<RenderCmdOptions>();
  CLI::App* sub = app.add_subcommand("render",
                                     "Draw a level as PNG: floor plan, rooms tinted by category, objects "
                                     "coloured by class, legend, scale bar");
  sub->add_option("map", o->map, "A map (NAME.floorcue.json) or a MAPhisto folder / floor.config")
      ->required();
  sub->add_option("-o,--output", o->out, "PNG file to write (replaced atomically)")->required();
  sub->add_option("--level", o->level, "Id of the level to draw (default: the first)");
  sub->add_option("--scale", o->scale, "Image pixels per floor-plan pixel")
      ->check(CLI::Range(1, kMaxRenderScale))
      ->capture_default_str();
  sub->add_flag("--no-legend", o->no_legend, "Leave out the legend of categories and classes");
  sub->callback([o, &run] { run = [o] { return run_render(*o); }; });
}

}  // namespace

FLOORCUE_COMMAND(30, register_render);

}  // namespace floorcue::cli
