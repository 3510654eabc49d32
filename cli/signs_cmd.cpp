#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/map_input.hpp"
#include "core/common/error.hpp"
#include "core/map/native_format.hpp"
#include "core/signs/sign_placement.hpp"
#include "core/signs/sign_reading.hpp"

namespace floorcue::cli {

namespace {

struct SignsPlaceOptions {
  std::string map;
  std::string out;
  bool in_place = false;
  std::string door_class = "door";
  double offset_m = 0.3;
};

struct SignsListOptions {
  std::string map;
  SignReadingConfig reading;
};

int run_signs_place(const SignsPlaceOptions& o) {
  LoadedMap loaded = load_map_input(o.map);
  print_import_warnings(loaded, std::cerr);
  if (o.in_place && loaded.imported) {
    throw Error("--in-place rewrites native maps only; write a floorcue map with -o OUT.floorcue.json", {o.map});
  }
  SemanticMap& map = loaded.map;
  size_t placed = 0;
  for (size_t i = 0; i < map.levels.size(); ++i) {
    const SignPlacement p = place_door_signs(map, i, o.door_class, o.offset_m);
    Level& level = map.levels[i];
    for (const Sign& s : p.placed) {
      std::cout << "level " << level.id << ": sign " << s.id << " \"" << level.sign_text(s) << "\" at ("
                << std::fixed << std::setprecision(2) << s.position.x() << ", " << s.position.y() << ")\n";
      level.signs.push_back(s);
    }
    for (const std::string& why : p.skipped) std::cerr << "level " << level.id << ": no sign for " << why << "\n";
    placed += p.placed.size();
  }
  std::cout << placed << " sign" << (placed == 1 ? "" : "s") << " placed\n";
  write_edited_map(map, o.out, o.in_place);
  return kExitOk;
}

int run_signs_list(const SignsListOptions& o) {
  const LoadedMap loaded = load_map_input(o.map);
  print_import_warnings(loaded, std::cerr);
  for (const Level& level : loaded.map.levels) {
    const double cell_area = std::pow(level.floor_plan.grid.resolution_m_per_px(), 2);
    std::cout << "level " << level.id << ": " << level.signs.size() << " signs\n";
    for (const Sign& s : level.signs) {
      const Room* room = level.find_room(s.room_id);
      const size_t cells = readable_cells(level.floor_plan.grid, s, o.reading).size();
      std::cout << "  sign " << std::setw(3) << s.id << "  \"" << level.sign_text(s) << "\"  room "
                << (room == nullptr ? std::string("-") : std::to_string(room->id)) << "  at (" << std::fixed
                << std::setprecision(2) << s.position.x() << ", " << s.position.y() << ") facing "
                << std::setprecision(0) << s.facing_rad * 180.0 / 3.141592653589793 << " deg, readable from "
                << std::setprecision(1) << static_cast<double>(cells) * cell_area << " m2\n";
    }
  }
  return kExitOk;
}

void register_signs(CLI::App& app, Runner& run) {
  CLI::App* sub = app.add_subcommand("signs", "Work on the text signs of a map (docs/signs.md)");
  sub->require_subcommand(1);
  auto p = std::make_shared<SignsPlaceOptions>();
  CLI::App* place = sub->add_subcommand(
      "place",
      "Give every named room without a sign a door sign: on the wall beside its door, on the side it is "
      "entered from, facing away from the room, showing the room's name. Corridors get none. Without -o "
      "or --in-place it only prints the signs it would place and writes nothing");
  place->add_option("map", p->map, "A map (NAME.floorcue.json) or a MAPhisto folder / floor.config")->required();
  CLI::Option* out = place->add_option("-o,--output", p->out, "Write the result to this map file");
  place->add_flag("--in-place", p->in_place, "Rewrite MAP itself (atomically; native maps only)")->excludes(out);
  place->add_option("--door-class", p->door_class, "Class of the door objects")->capture_default_str();
  place->add_option("--offset", p->offset_m, "Metres between the door's edge and the sign")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 5.0));
  place->callback([p, &run] { run = [p] { return run_signs_place(*p); }; });

  auto l = std::make_shared<SignsListOptions>();
  CLI::App* list = sub->add_subcommand("list", "List the signs of a map and the floor area each can be read from");
  list->add_option("map", l->map, "A map (NAME.floorcue.json) or a MAPhisto folder / floor.config")->required();
  list->add_option("--range", l->reading.max_range_m, "Reading distance, metres")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  list->add_option("--min-range", l->reading.min_range_m, "Closest reading distance, metres")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  list->add_option("--angle", l->reading.max_angle_rad, "Largest reading angle off the sign's normal, radians")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1.5707963267948966));
  list->callback([l, &run] { run = [l] { return run_signs_list(*l); }; });
}

}  // namespace

FLOORCUE_COMMAND(72, register_signs);

}  // namespace floorcue::cli
