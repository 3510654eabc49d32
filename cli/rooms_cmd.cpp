#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/map_input.hpp"
#include "cli/room_segmentation_options.hpp"
#include "core/common/error.hpp"
#include "core/map/native_format.hpp"
#include "core/map/room_segmentation.hpp"

namespace floorcue::cli {

namespace {

namespace fs = std::filesystem;

struct RoomsSegmentOptions {
  std::string map;
  std::string out;
  bool in_place = false;
  RoomSegmentationConfig config;
};

void print_summary(const SemanticMap& map, const std::vector<size_t>& old_counts, std::ostream& out) {
  for (const Level& level : map.levels) {
    const size_t i = static_cast<size_t>(&level - map.levels.data());
    out << "level " << level.id << ": " << level.rooms.size() << " rooms (replacing " << old_counts[i]
        << ")\n";
    for (const Room& r : level.rooms) {
      const Rect box = bounding_box(r.region);
      out << "  room " << std::setw(3) << r.id << ": " << std::fixed << std::setprecision(1) << std::setw(7)
          << signed_area(r.region) << " m2, centre (" << std::setprecision(2) << box.center().x() << ", "
          << box.center().y() << "), " << r.region.size() << " vertices\n";
    }
  }
}

int run_rooms_segment(const RoomsSegmentOptions& o) {
  LoadedMap loaded = load_map_input(o.map);
  print_import_warnings(loaded, std::cerr);
  if (o.in_place && loaded.imported) {
    throw Error("--in-place rewrites native maps only; write a floorcue map with -o OUT.floorcue.json",
                {o.map});
  }
  SemanticMap& map = loaded.map;
  std::vector<size_t> old_counts;
  for (const Level& level : map.levels) old_counts.push_back(level.rooms.size());
  Diagnostics warnings;
  (void)resegment_rooms(map, o.config, &warnings);
  print_segmentation_warnings(warnings, map, o.map, std::cerr);
  print_summary(map, old_counts, std::cout);
  write_edited_map(map, o.out, o.in_place);
  return kExitOk;
}

void register_rooms(CLI::App& app, Runner& run) {
  CLI::App* sub = app.add_subcommand("rooms", "Work on the rooms of a map");
  sub->require_subcommand(1);
  auto o = std::make_shared<RoomsSegmentOptions>();
  CLI::App* seg = sub->add_subcommand(
      "segment",
      "Replace the rooms of every level with rooms segmented automatically from its floor plan "
      "(docs/room-segmentation.md). Names and categories of the old rooms are dropped; objects stay. "
      "Without -o or --in-place it only prints the rooms it would create and writes nothing");
  seg->add_option("map", o->map, "A map (NAME.floorcue.json) or a MAPhisto folder / floor.config")
      ->required();
  CLI::Option* out = seg->add_option("-o,--output", o->out, "Write the result to this map file");
  seg->add_flag("--in-place", o->in_place, "Rewrite MAP itself (atomically; native maps only)")
      ->excludes(out);
  add_room_segmentation_options(seg, o->config);
  seg->callback([o, &run] { run = [o] { return run_rooms_segment(*o); }; });
}

}  // namespace

FLOORCUE_COMMAND(70, register_rooms);

}  // namespace floorcue::cli
