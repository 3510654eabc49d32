#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "cli/commands.hpp"
#include "cli/import_rosbag_cmd.hpp"
#include "cli/map_input.hpp"
#include "core/map/maphisto.hpp"
#include "core/map/native_format.hpp"

namespace floorcue::cli {

namespace {

namespace fs = std::filesystem;

struct ImportOptions {
  std::string path;
  std::string out;
};

// Floor plan images are referenced relative to the folder of the map file being written.
void relocate_images(SemanticMap& map, const fs::path& out_file) {
  const fs::path out_dir = fs::absolute(out_file).parent_path();
  for (Level& level : map.levels) {
    const fs::path relative = fs::relative(fs::absolute(level.floor_plan.image), out_dir);
    if (!relative.empty()) level.floor_plan.image = relative.generic_string();
  }
}

int run_import_maphisto(const ImportOptions& o) {
  LoadedMap loaded;
  MaphistoImport imported = import_maphisto(o.path);
  loaded.map = std::move(imported.map);
  loaded.import_warnings = std::move(imported.warnings);
  loaded.imported = true;
  print_import_warnings(loaded, std::cerr);
  SemanticMap& map = loaded.map;
  relocate_images(map, o.out);
  save_semantic_map(map, o.out);
  size_t rooms = 0;
  size_t objects = 0;
  for (const Level& l : map.levels) {
    rooms += l.rooms.size();
    objects += l.objects.size();
  }
  std::cout << o.out << ": " << rooms << " rooms, " << objects << " objects, " << map.classes.size()
            << " classes, " << map.categories.size() << " categories (" << loaded.import_warnings.size()
            << " import warnings)\n";
  return kExitOk;
}

void register_import(CLI::App& app, Runner& run) {
  CLI::App* sub =
      app.add_subcommand("import", "Convert a map, or a ROS bag, from another format into floorcue's");
  sub->require_subcommand(1);
  auto o = std::make_shared<ImportOptions>();
  CLI::App* mh = sub->add_subcommand(
      "maphisto",
      "Import a MAPhisto / hsmcl folder (floor.config, roomseg.png, floor plan and YAML). Defects are "
      "repaired where the meaning is clear and reported on stderr as warnings (file:line: pointer)");
  mh->add_option("path", o->path, "The MAPhisto folder or its floor.config")->required();
  mh->add_option("-o,--output", o->out, "The map to write (NAME.floorcue.json)")->required();
  mh->callback([o, &run] { run = [o] { return run_import_maphisto(*o); }; });
  register_import_rosbag(*sub, run);
}

}  // namespace

FLOORCUE_COMMAND(60, register_import);

}  // namespace floorcue::cli
