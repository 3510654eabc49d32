// floorcue cad layers|import|reimport: semantic maps from CAD drawings (docs/cad-import.md).

#include <iostream>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/cad_cmd.hpp"
#include "cli/commands.hpp"
#include "cli/map_input.hpp"
#include "core/cad/cad_reader.hpp"
#include "core/cad/cad_reimport.hpp"
#include "core/common/error.hpp"
#include "core/map/native_format.hpp"
#include "core/render/map_render.hpp"
#include "core/render/png.hpp"

namespace floorcue::cli {

namespace {

struct CadCmdOptions {
  std::string input;  // drawing (layers, import) or map (reimport)
  std::string output;
  std::string drawing;  // reimport: another drawing than the recorded one
  std::string preview;
  bool json = false;
  bool force = false;
  CadOptionFlags flags;
};

void print_warnings(const Diagnostics& warnings) {
  for (const Diagnostic& d : warnings) {
    std::cerr << (d.severity == Severity::kInfo ? "note: " : "warning: ") << d.message;
    if (d.x_m && d.y_m) std::cerr << " (at " << *d.x_m << ", " << *d.y_m << " m)";
    std::cerr << "\n";
  }
}

void print_summary(const CadImportSummary& s, std::ostream& out) {
  out << "units " << s.units << " (" << s.units_source << "), " << s.wall_entities << " wall entities, "
      << s.rooms << " rooms (" << s.named_rooms << " named from " << s.label_count << " labels), " << s.doors
      << " doors";
  if (s.door_swings > 0) out << " (" << s.door_swings << " drawn as swings)";
  if (s.doors_not_in_gap > 0) out << " (" << s.doors_not_in_gap << " not in a wall opening)";
  out << ", " << s.fixtures << " fixtures";
  if (s.rooms_with_area > 0) out << ", " << s.rooms_with_area << " room areas";
  if (s.layers_guessed) out << "; layer roles guessed";
  out << "\n";
}

// `text` left-aligned in `width` characters (UTF-8 aware: "Døre" is four characters).
std::string padded(const std::string& text, size_t width) {
  size_t chars = 0;
  for (const char c : text) chars += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  return text + std::string(chars < width ? width - chars : 1, ' ');
}

void write_preview(const SemanticMap& map, const std::string& path) {
  if (path.empty()) return;
  write_png(path, render_map(map, map.levels.front()));
  std::cerr << "preview: " << path << "\n";
}

int run_layers(const CadCmdOptions& o) {
  const CadImportOptions options = import_options_from_flags(o.flags, CadImportOptions{});
  const CadDrawing drawing = read_cad_drawing(o.input);
  const nlohmann::ordered_json j = layers_json(drawing, options.layers, options.guess_layers);
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }
  std::cout << "drawing: " << o.input << " (" << drawing.format << ", $INSUNITS "
            << (drawing.insunits ? std::to_string(*drawing.insunits) : std::string("none")) << ")\n";
  const bool guessed = j["roles_from"] == "guess";
  if (guessed) {
    std::cout << "roles: guessed from the layers' names and contents (no linework on a layer the wall "
                 "patterns match)\n";
  }
  std::cout << padded("layer", 28) << padded("role", 13) << padded("count", 8) << padded("entities", 40) << "why\n";
  std::string other_guesses;
  for (const auto& l : j["layers"]) {
    std::string kinds;
    for (const auto& [type, n] : l["entities"].items())
      kinds += (kinds.empty() ? "" : ", ") + type + " " + n.dump();
    const std::string role = l["role"].get<std::string>() + (l["doors_too"].get<bool>() ? "+doors" : "");
    std::cout << padded(l["name"].get<std::string>(), 28) << padded(role, 13)
              << padded(std::to_string(l["count"].get<int>()), 8) << padded(kinds, 40) << l["why"].get<std::string>()
              << "\n";
    if (!guessed && l.contains("guess") &&
        (l["guess"]["role"] != l["role"] || l["guess"]["doors_too"] != l["doors_too"])) {
      other_guesses += "  " + l["name"].get<std::string>() + ": " + l["guess"]["role"].get<std::string>() +
                       (l["guess"]["doors_too"].get<bool>() ? "+doors" : "") + " (" +
                       l["guess"]["reason"].get<std::string>() + ")\n";
    }
  }
  if (!other_guesses.empty()) {
    std::cout << "guessed roles, which `cad import` uses if the walls above enclose no room:\n" << other_guesses;
  }
  for (const std::string& n : drawing.notes) std::cout << "note: " << n << "\n";
  return kExitOk;
}

int run_import(const CadCmdOptions& o) {
  return run_new_from_cad(o.input, o.output, o.force, o.flags, o.preview);
}

int run_reimport(const CadCmdOptions& o) {
  const SemanticMap map = load_semantic_map(o.input);
  if (!o.preview.empty()) refuse_to_overwrite_floor_plans(o.preview, map, "--preview");
  const CadImportOptions options = import_options_from_flags(o.flags, recorded_import_options(map));
  CadReimportResult result = reimport_cad(map, o.drawing, options);
  print_warnings(result.import.warnings);
  const std::string out = o.output.empty() ? o.input : o.output;
  if (out != o.input) rebase_cad_source(result.import.map, out);
  save_map_and_floor_plans(result.import.map, out);
  const CadReimportReport& r = result.report;
  std::cerr << "objects: " << r.objects_kept << " kept (yours), " << r.objects_updated << " updated, "
            << r.objects_added << " added, " << r.objects_removed << " removed; rooms: " << r.rooms_matched
            << " matched, " << r.rooms_added << " added, " << r.rooms_dropped << " removed, " << r.rooms_kept
            << " kept (yours)\n";
  write_preview(result.import.map, o.preview);
  std::cout << out << "\n";
  return kExitOk;
}

}  // namespace

void add_cad_layer_flags(CLI::App& sub, CadOptionFlags& f) {
  const CadLayerPatterns d;
  const auto joined = [](const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& p : v) s += (s.empty() ? "" : ",") + p;
    return s;
  };
  sub.add_option("--wall-layers", f.wall_layers,
                 "Layers holding walls, comma-separated globs (default " + joined(d.walls) + ")");
  sub.add_option("--door-layers", f.door_layers, "Layers holding doors (default " + joined(d.doors) + ")");
  sub.add_option("--label-layers", f.label_layers,
                 "Layers holding room labels, TEXT/MTEXT (default " + joined(d.labels) + ")");
  sub.add_option(
      "--ignore-layers", f.ignored_layers,
      "Layers that are never walls, doors or labels (default " + joined(d.ignored) + "; - for none)");
}

void add_cad_option_flags(CLI::App& sub, CadOptionFlags& f) {
  sub.add_option("--resolution", f.resolution_m_per_px, "Floor plan cell size in metres (default 0.05)")
      ->check(CLI::PositiveNumber);
  add_cad_drawing_flags(sub, f);
}

void add_cad_drawing_flags(CLI::App& sub, CadOptionFlags& f) {
  sub.add_option(
      "--units", f.units,
      "Drawing unit: auto (the drawing's $INSUNITS), mm, cm, dm, m, in, ft (an explicit unit wins over "
      "$INSUNITS)");
  add_cad_layer_flags(sub, f);
  sub.add_option("--door-blocks", f.door_blocks, "Block names that are doors on any layer (default *DOOR*)");
  sub.add_option("--blocks", f.block_classes_file,
                 "JSON file mapping block-name globs to object classes, e.g. {\"SINK*\": \"sink\"}");
}

bool is_cad_drawing_path(const std::string& path) { return !cad_format_for(path).empty(); }

int run_new_from_cad(const std::string& drawing, const std::string& output, bool force,
                     const CadOptionFlags& flags, const std::string& preview, const CadImportOptions& base) {
  if (std::filesystem::exists(output) && !force) {
    throw Error("the map already exists; pass --force to replace it (or use `floorcue cad reimport`)",
                {output});
  }
  CadImportOptions options = import_options_from_flags(flags, base);
  options.map_path = output;
  options.image = default_floor_plan_image(output);
  if (!preview.empty()) {
    refuse_to_overwrite_floor_plan(preview, std::filesystem::path(output).parent_path() / options.image,
                                   "--preview");
  }
  CadImportResult result = new_map_from_cad(drawing, options);
  print_warnings(result.warnings);
  save_map_and_floor_plans(result.map, output);
  print_summary(result.summary, std::cerr);
  write_preview(result.map, preview);
  std::cout << output << "\n";
  return kExitOk;
}

namespace {

void add_import_flags(CLI::App* sub, CadCmdOptions& o) {
  add_cad_option_flags(*sub, o.flags);
  sub->add_option("--preview", o.preview, "Also render the new map to this PNG (floorcue render)");
}

void register_cad(CLI::App& app, Runner& run) {
  auto o = std::make_shared<CadCmdOptions>();
  // Not cad_support_available() here: that loads the formats plugin, which every command would
  // then pay for (core/formats/formats_plugin.hpp). A build without it says so when run.
  CLI::App* cad = app.add_subcommand("cad", "Semantic maps from CAD floor plans (DXF, DWG R2000, SVG)");
  cad->require_subcommand(1);

  CLI::App* layers = cad->add_subcommand("layers",
                                         "List a drawing's layers: entity counts and types, and the "
                                         "role each gets (walls, doors, labels, ignored)");
  layers->add_option("drawing", o->input, "A .dxf, .dwg or .svg drawing")->required();
  layers->add_flag("--json", o->json, "Print one JSON object instead of a table");
  add_cad_layer_flags(*layers, o->flags);
  layers->callback([o, &run] { run = [o] { return run_layers(*o); }; });

  CLI::App* import = cad->add_subcommand("import",
                                         "Make a new map from a drawing: walls as the floor plan, "
                                         "rooms named from labels, doors and fixtures as objects");
  import->add_option("drawing", o->input, "A .dxf, .dwg or .svg drawing")->required();
  import->add_option("-o,--output", o->output, "The map to write (NAME.floorcue.json; NAME.png beside it)")
      ->required();
  import->add_flag("--force", o->force, "Replace an existing map");
  add_import_flags(import, *o);
  import->callback([o, &run] { run = [o] { return run_import(*o); }; });

  CLI::App* reimport = cad->add_subcommand("reimport",
                                           "Update a map from its (changed) drawing, keeping your "
                                           "objects, room names and categories");
  reimport->add_option("map", o->input, "A map made by `floorcue cad import` (NAME.floorcue.json)")
      ->required();
  reimport->add_option("--drawing", o->drawing, "Read this drawing instead of the recorded one");
  reimport->add_option("-o,--output", o->output, "Write the result here instead of replacing the map");
  add_import_flags(reimport, *o);
  reimport->callback([o, &run] { run = [o] { return run_reimport(*o); }; });
}

}  // namespace

FLOORCUE_COMMAND(15, register_cad);

}  // namespace floorcue::cli
