#include <algorithm>
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/map_input.hpp"
#include "core/common/error.hpp"
#include "core/map/maphisto.hpp"

namespace floorcue::cli {

namespace {

struct ExportOptions {
  std::string map;
  std::string out;
  std::string level;
};

size_t choose_level(const SemanticMap& map, const std::string& wanted) {
  std::string ids;
  for (const Level& l : map.levels) ids += (ids.empty() ? "" : ", ") + l.id;
  if (wanted.empty()) {
    if (map.levels.size() == 1) return 0;
    throw Error(
        "the map has " + std::to_string(map.levels.size()) + " levels (" + ids + "); choose one with --level",
        {map.path.string()});
  }
  const auto it =
      std::find_if(map.levels.begin(), map.levels.end(), [&](const Level& l) { return l.id == wanted; });
  if (it == map.levels.end())
    throw Error("no level \"" + wanted + "\" (levels: " + ids + ")", {map.path.string()});
  return static_cast<size_t>(it - map.levels.begin());
}

int run_export_maphisto(const ExportOptions& o) {
  const LoadedMap loaded = load_map_input(o.map);
  print_import_warnings(loaded, std::cerr);
  const size_t level = choose_level(loaded.map, o.level);
  const Diagnostics notes = export_maphisto(loaded.map, level, o.out);
  for (const Diagnostic& d : notes) std::cerr << to_string(d.severity) << ": " << d.message << "\n";
  const Level& l = loaded.map.levels[level];
  std::cout << o.out << ": level " << l.id << ", " << l.rooms.size() << " rooms, " << l.objects.size()
            << " objects, " << loaded.map.classes.size() << " class masks\n";
  return kExitOk;
}

void register_export(CLI::App& app, Runner& run) {
  CLI::App* sub = app.add_subcommand("export", "Write a floorcue map in another format");
  sub->require_subcommand(1);
  auto o = std::make_shared<ExportOptions>();
  CLI::App* mh = sub->add_subcommand(
      "maphisto",
      "Write one level as a MAPhisto / hsmcl folder: floor.config, roomseg.png, the floor plan and its "
      "YAML, and SemMaps/<class>.png masks for hsmcl's localizer");
  mh->add_option("map", o->map, "A map (NAME.floorcue.json) or a MAPhisto folder / floor.config")->required();
  mh->add_option("-o,--output", o->out, "The folder to write (created if needed)")->required();
  mh->add_option("--level", o->level, "Id of the level to write (needed when the map has several)");
  mh->callback([o, &run] { run = [o] { return run_export_maphisto(*o); }; });
}

}  // namespace

FLOORCUE_COMMAND(61, register_export);

}  // namespace floorcue::cli
