#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/map_input.hpp"

namespace floorcue::cli {

namespace {

struct InfoOptions {
  std::string map;
  bool json = false;
};

nlohmann::ordered_json info_json(const SemanticMap& map) {
  nlohmann::ordered_json j;
  j["file"] = map.path.string();
  j["name"] = map.name;
  j["classes"] = map.classes.size();
  j["categories"] = map.categories.size();
  size_t rooms = 0;
  size_t objects = 0;
  std::map<std::string, int> by_category;
  std::map<std::string, int> by_class;
  nlohmann::ordered_json levels = nlohmann::ordered_json::array();
  for (const Level& l : map.levels) {
    const OccupancyGrid& g = l.floor_plan.grid;
    nlohmann::ordered_json lj;
    lj["id"] = l.id;
    lj["name"] = l.name;
    lj["image"] = l.floor_plan.image;
    lj["width_px"] = g.width_px();
    lj["height_px"] = g.height_px();
    lj["width_m"] = g.width_m();
    lj["height_m"] = g.height_m();
    lj["resolution_m_per_px"] = l.floor_plan.params.resolution_m_per_px;
    lj["origin"] = {l.floor_plan.params.origin_x_m, l.floor_plan.params.origin_y_m,
                    l.floor_plan.params.origin_yaw_rad};
    lj["rooms"] = l.rooms.size();
    lj["objects"] = l.objects.size();
    levels.push_back(lj);
    rooms += l.rooms.size();
    objects += l.objects.size();
    for (const Room& r : l.rooms) ++by_category[r.category.empty() ? "(none)" : r.category];
    for (const Object& o : l.objects) ++by_class[o.class_name];
  }
  j["rooms"] = rooms;
  j["objects"] = objects;
  j["levels"] = levels;
  j["rooms_by_category"] = by_category;
  j["objects_by_class"] = by_class;
  return j;
}

void print_text(const nlohmann::ordered_json& j, std::ostream& out) {
  out << "map:        " << j["file"].get<std::string>();
  if (!j["name"].get<std::string>().empty()) out << " (" << j["name"].get<std::string>() << ")";
  out << "\n";
  out << "levels:     " << j["levels"].size() << "\n";
  for (const auto& l : j["levels"]) {
    std::ostringstream size;
    size << std::fixed << std::setprecision(2) << l["width_m"].get<double>() << " x "
         << l["height_m"].get<double>() << " m";
    out << "  level " << l["id"].get<std::string>() << ": " << l["image"].get<std::string>() << ", "
        << l["width_px"] << " x " << l["height_px"] << " px = " << size.str() << " at "
        << l["resolution_m_per_px"].get<double>() << " m/px, origin (" << l["origin"][0].get<double>() << ", "
        << l["origin"][1].get<double>() << ", " << l["origin"][2].get<double>() << "), " << l["rooms"]
        << " rooms, " << l["objects"] << " objects\n";
  }
  out << "rooms:      " << j["rooms"] << "\n";
  out << "objects:    " << j["objects"] << "\n";
  out << "classes:    " << j["classes"] << "\n";
  out << "categories: " << j["categories"] << "\n";
  out << "rooms by category:\n";
  for (const auto& [k, v] : j["rooms_by_category"].items())
    out << "  " << std::left << std::setw(14) << k << v << "\n";
  out << "objects by class:\n";
  for (const auto& [k, v] : j["objects_by_class"].items())
    out << "  " << std::left << std::setw(14) << k << v << "\n";
}

int run_info(const InfoOptions& o) {
  const LoadedMap loaded = load_map_input(o.map);
  print_import_warnings(loaded, std::cerr);
  const auto j = info_json(loaded.map);
  if (o.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    print_text(j, std::cout);
  }
  return kExitOk;
}

}  // namespace

namespace {
void register_info(CLI::App& app, Runner& run) {
  auto o = std::make_shared<InfoOptions>();
  CLI::App* sub = app.add_subcommand(
      "info", "Summarize a map: levels (size, resolution, origin), rooms by category, objects by class");
  sub->add_option("map", o->map, "A map (NAME.floorcue.json) or a MAPhisto folder / floor.config")
      ->required();
  sub->add_flag("--json", o->json, "Print one JSON object instead of text");
  sub->callback([o, &run] { run = [o] { return run_info(*o); }; });
}

}  // namespace

FLOORCUE_COMMAND(10, register_info);

}  // namespace floorcue::cli
