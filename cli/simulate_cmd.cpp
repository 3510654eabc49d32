// floorcue simulate: a sensor log (log v1) of the robot driving through a simulated world
// made from a map (docs/simulation.md).

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "cli/commands.hpp"
#include "cli/map_input.hpp"
#include "cli/progress_bar.hpp"
#include "core/common/error.hpp"
#include "core/common/json_text.hpp"
#include "core/sim/simulator.hpp"

namespace floorcue::cli {

namespace {

struct SimulateOptions {
  std::string map;
  std::string route;
  int random_goals = 10;
  bool tour = false;
  double duration_s = 120.0;
  uint64_t seed = 1;
  std::string start;
  std::string rig;
  std::string world;
  std::string level;
  std::string output;
  bool print_defaults = false;
  bool quiet = false;
};

// --world is either a world file (format floorcue-sim-world), returned parsed, or a map that
// stands for the true world (nullopt).
std::optional<sim::WorldConfig> world_config_at(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read the world", {path});
  std::ostringstream text;
  text << in.rdbuf();
  if (text.str().find("\"floorcue-sim-world\"") == std::string::npos) return std::nullopt;
  return sim::parse_world_config(text.str(), path);
}

int run_simulate(const SimulateOptions& o) {
  sim::SimulationConfig config;
  if (o.print_defaults) {
    nlohmann::ordered_json j;
    j["rig"] = sim::to_json(config.rig);
    j["world"] = sim::to_json(config.world);
    std::cout << dump_canonical(j);
    return kExitOk;
  }
  if (o.map.empty() || o.output.empty())
    throw Error("simulate needs MAP and -o LOG (see floorcue simulate --help)");
  if (!(o.duration_s > 0.0)) throw Error("--duration must be a positive number of seconds");
  if (!o.rig.empty()) config.rig = sim::load_sensor_rig(o.rig);
  LoadedMap loaded = load_map_input(o.map);
  print_import_warnings(loaded, std::cerr);
  std::optional<LoadedMap> world_map;
  if (!o.world.empty()) {
    if (std::optional<sim::WorldConfig> world = world_config_at(o.world)) {
      config.world = *world;
    } else {
      // A map of the true world: its objects are where they really are.
      world_map = load_map_input(o.world);
      print_import_warnings(*world_map, std::cerr);
      config.world = sim::WorldConfig::for_true_map();
    }
  }
  const SemanticMap& world = world_map ? world_map->map : loaded.map;
  config.level = level_index(world, o.level);
  config.seed = o.seed;
  config.duration_s = o.duration_s;
  config.random_goals = o.random_goals;
  config.tour = o.tour;
  if (!o.start.empty()) {
    std::istringstream in(o.start);
    double x = 0.0, y = 0.0;
    char comma = 0;
    if (!(in >> x >> comma >> y) || comma != ',' || !(in >> std::ws).eof()) {
      throw Error("--start expects X,Y in map metres, not \"" + o.start + "\"");
    }
    config.start = Point2(x, y);
  }
  if (!o.route.empty()) {
    const sim::RouteFile route = sim::load_route(o.route);
    config.waypoints = route.waypoints;
    config.start_yaw_rad = route.start_yaw_rad;
  }
  ProgressBar bar(!o.quiet && ::isatty(STDERR_FILENO) != 0);
  const sim::SimulationSummary s =
      sim::simulate_to_file(world, config, o.output, [&](double f) { bar.show(f, f * o.duration_s); });
  bar.done();
  std::printf("log:        %s (%zu records)\n", o.output.c_str(), s.records);
  std::printf("run:        %.1f s, %.1f m driven, seed %llu\n", s.duration_s, s.distance_m,
              static_cast<unsigned long long>(config.seed));
  std::printf("sensors:    %zu scans, %zu images with %zu detections, %zu text reads\n", s.scans,
              s.detection_images, s.detections, s.text_reads);
  std::printf("world:      %zu objects, %zu closed doors, %d clutter boxes, %d people\n", s.world_objects,
              s.closed_doors, s.clutter_boxes, config.world.people);
  std::string rooms;
  for (const std::string& r : s.rooms_visited) rooms += (rooms.empty() ? "" : ", ") + r;
  std::printf("rooms:      %zu visited%s%s\n", s.rooms_visited.size(), rooms.empty() ? "" : ": ",
              rooms.c_str());
  if (o.tour) {
    std::printf("tour:       %zu rooms reachable from the start, %.1f s to visit them all%s\n", s.tour_rooms,
                s.tour_s, s.tour_s > o.duration_s ? " (longer than --duration: cut short)" : "");
  }
  return kExitOk;
}

void register_simulate(CLI::App& app, Runner& run) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* sub = app.add_subcommand("simulate",
                                     "Simulate a sensor log (log v1): the robot drives a collision-free "
                                     "route through a world made from the map, "
                                     "differing from it as real buildings do (docs/simulation.md)");
  sub->add_option("map", o->map,
                  "The map (NAME.floorcue.json or a MAPhisto folder); the world is made from it");
  sub->add_option("-o,--output", o->output, "The log to write (.jsonl, or .jsonl.gz for gzip)");
  auto* route =
      sub->add_option("--route", o->route, "Waypoints to visit in order (schemas/sim-route.schema.json)");
  auto* random_route =
      sub->add_option(
             "--random-route", o->random_goals,
             "Visit N random places in random rooms (default 10); more are added until --duration is filled")
          ->check(CLI::NonNegativeNumber)
          ->excludes(route);
  sub->add_flag("--tour", o->tour,
                "Visit every room reachable from the start first, the nearest next, as the paper's sequences "
                "traverse their floor; random places fill the rest of --duration")
      ->excludes(route)
      ->excludes(random_route);
  sub->add_option("--start", o->start,
                  "X,Y: where a random route starts, or the nearest place within 2 m where the robot fits "
                  "(default: random)")
      ->excludes(route);
  sub->add_option("--duration", o->duration_s, "Seconds of log (default 120); a --route may end earlier");
  sub->add_option("--seed", o->seed, "Random seed (default 1): same inputs and seed, same log");
  sub->add_option("--rig", o->rig,
                  "Sensor rig (schemas/sensor-rig.schema.json; default: the paper's YouBot)");
  sub->add_option(
      "--world", o->world,
      "How the world differs from the map (schemas/sim-world.schema.json), or a second map that stands for "
      "the true world");
  sub->add_option("--level", o->level, "Level id (default: the first)");
  sub->add_flag("--print-defaults", o->print_defaults, "Print the default rig and world as JSON, then exit");
  sub->add_flag("-q,--quiet", o->quiet, "No progress bar");
  sub->callback([o, &run] { run = [o] { return run_simulate(*o); }; });
}

}  // namespace

FLOORCUE_COMMAND(65, register_simulate);

}  // namespace floorcue::cli
