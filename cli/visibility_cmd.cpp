// floorcue visibility build | check | show: the semantic visibility maps (paper Sec. III-D)
// and their cache file (core/visibility/).

#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "cli/commands.hpp"
#include "cli/map_input.hpp"
#include "core/common/error.hpp"
#include "core/render/map_render.hpp"
#include "core/render/png.hpp"
#include "core/visibility/visibility_cache.hpp"
#include "core/visibility/visibility_picture.hpp"

namespace floorcue::cli {

namespace {

struct VisibilityCmdOptions {
  std::string map;
  std::string out;
  std::string cache;
  std::string level;
  std::string class_name;
  std::string at;
  VisibilityConfig config;
  int scale = 2;
};

std::filesystem::path output_path(const VisibilityCmdOptions& o) {
  return o.out.empty() ? default_visibility_cache_path(o.map) : std::filesystem::path(o.out);
}

int run_build(const VisibilityCmdOptions& o) {
  const LoadedMap loaded = load_map_input(o.map);
  print_import_warnings(loaded, std::cerr);
  std::vector<VisibilityMap> levels;
  for (size_t i = 0; i < loaded.map.levels.size(); ++i) {
    const auto start = std::chrono::steady_clock::now();
    levels.push_back(VisibilityMap::build(loaded.map, i, o.config));
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    const VisibilityMap& v = levels.back();
    std::cout << "level " << v.level_id() << ": " << v.width_px() << " x " << v.height_px() << " cells, "
              << v.bins() << " bins, " << v.slots().slots() << " modelled classes, " << std::fixed
              << std::setprecision(1) << static_cast<double>(v.memory_bytes()) / (1024.0 * 1024.0)
              << " MiB, built in " << std::setprecision(3) << took.count() << " s\n";
  }
  const std::filesystem::path out = output_path(o);
  save_visibility_cache(out, levels);
  std::cout << "wrote " << out.string() << "\n";
  return kExitOk;
}

int run_check(const VisibilityCmdOptions& o) {
  const LoadedMap loaded = load_map_input(o.map);
  print_import_warnings(loaded, std::cerr);
  const CacheCheck check = check_visibility_cache(o.cache, loaded.map);
  if (check.status == CacheCheck::Status::kMatch) {
    std::cout << o.cache << ": up to date with " << o.map << "\n";
    return kExitOk;
  }
  std::cout << check.reason << "\n";
  return kExitFindings;
}

Point2 parse_point(const std::string& text) {
  std::istringstream in(text);
  double x = 0;
  double y = 0;
  char comma = 0;
  if (!(in >> x >> comma >> y) || comma != ',' || !(in >> std::ws).eof() || !std::isfinite(x) ||
      !std::isfinite(y)) {
    throw Error("--at wants X,Y in metres (e.g. 3.5,-2), got '" + text + "'");
  }
  return {x, y};
}

int run_show(const VisibilityCmdOptions& o) {
  const LoadedMap loaded = load_map_input(o.map);
  print_import_warnings(loaded, std::cerr);
  const SemanticMap& map = loaded.map;
  const Level& level = find_level(map, o.level);
  const auto level_index = static_cast<size_t>(&level - map.levels.data());
  const int class_index = map.class_index(o.class_name);
  if (class_index < 0) throw Error("the map has no class '" + o.class_name + "'");
  if (map.classes[static_cast<size_t>(class_index)].dynamic) {
    throw Error("class '" + o.class_name + "' is dynamic: dynamic classes are not in the visibility model");
  }
  VisibilityPictureOptions picture;
  picture.render.scale = o.scale;
  if (!o.at.empty()) picture.at = parse_point(o.at);
  std::optional<VisibilityMap> vis;
  if (!o.cache.empty()) {
    CachedVisibility cached = load_or_build_visibility(map, o.config, o.cache, false);
    if (!cached.from_cache) std::cerr << "note: not using the cache: " << cached.rebuilt_because << "\n";
    vis = std::move(cached.levels[level_index]);
  } else {
    vis = VisibilityMap::build(map, level_index, o.config);
  }
  write_png(o.out, render_visibility(map, level_index, *vis, class_index, picture));
  std::cout << "wrote " << o.out << "\n";
  return kExitOk;
}

void add_config_options(CLI::App* sub, VisibilityCmdOptions& o) {
  sub->add_option("--bins", o.config.bins, "Bearing bins per cell (10 degrees each at 36)")
      ->check(CLI::Range(1, kMaxVisibilityBins))
      ->capture_default_str();
  sub->add_option("--max-range", o.config.max_range_m,
                  "Rays see no farther than this, metres (0 = unlimited)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_option("--threads", o.config.threads,
                  "Builder threads (0 = all cores; results do not depend on it)")
      ->check(CLI::NonNegativeNumber);
}

void register_visibility(CLI::App& app, Runner& run) {
  auto o = std::make_shared<VisibilityCmdOptions>();
  CLI::App* vis = app.add_subcommand(
      "visibility",
      "Semantic visibility maps (which classes each free cell sees, in which bearings): build a "
      "cache file, check one against its map, draw one");
  vis->require_subcommand(1);
  const char* map_help = "A map (NAME.floorcue.json) or a MAPhisto folder / floor.config";

  CLI::App* build =
      vis->add_subcommand("build", "Build the visibility maps of every level and write the cache file");
  build->add_option("map", o->map, map_help)->required();
  build->add_option("-o,--output", o->out, "Cache file to write (default: NAME.visibility beside the map)");
  add_config_options(build, *o);
  build->callback([o, &run] { run = [o] { return run_build(*o); }; });

  CLI::App* check = vis->add_subcommand(
      "check", "Exit 0 when the cache file matches the map, 1 (with the reason) when it is stale or corrupt");
  check->add_option("map", o->map, map_help)->required();
  check->add_option("file", o->cache, "The cache file")->required();
  check->callback([o, &run] { run = [o] { return run_check(*o); }; });

  CLI::App* show = vis->add_subcommand(
      "show", "Draw a heat map of how many bins see a class from each cell; with --at, the visible bearings");
  show->add_option("map", o->map, map_help)->required();
  show->add_option("--class", o->class_name, "The class to show (e.g. door)")->required();
  show->add_option("--at", o->at, "X,Y in metres: also draw the rays that see the class from there");
  show->add_option("-o,--output", o->out, "PNG file to write (replaced atomically)")->required();
  show->add_option("--level", o->level, "Id of the level (default: the first)");
  show->add_option("--cache", o->cache, "Use this cache file when it matches the map (it is not written)");
  show->add_option("--scale", o->scale, "Image pixels per floor-plan pixel")
      ->check(CLI::Range(1, kMaxRenderScale))
      ->capture_default_str();
  add_config_options(show, *o);
  show->callback([o, &run] { run = [o] { return run_show(*o); }; });
}

}  // namespace

FLOORCUE_COMMAND(40, register_visibility);

}  // namespace floorcue::cli
