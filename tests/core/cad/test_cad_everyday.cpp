// Drawings as people really draw them (tests/data/cad/everyday_drawings.py), read through GDAL
// and imported without flags: everything on layer 0, German and Danish layer names, door swings
// without blocks, area labels. Expected rooms, openings and names come from that script.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/cad/cad_flags.hpp"
#include "core/cad/cad_import.hpp"
#include "core/cad/cad_reader.hpp"
#include "core/common/error.hpp"
#include "tests/core/cad/cad_test_support.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

using test::cad_drawings_dir;

const CadImportResult& everyday(const std::string& file) {
  static std::map<std::string, CadImportResult> cache;
  auto it = cache.find(file);
  if (it == cache.end()) it = cache.emplace(file, new_map_from_cad(cad_drawings_dir() / file)).first;
  return it->second;
}

std::set<std::string> everyday_room_names(const CadImportResult& r) {
  std::set<std::string> names;
  for (const Room& room : r.map.levels.at(0).rooms) names.insert(room.name);
  return names;
}

// An opening in a wall along x at y = wall_y, x0 .. x0 + width (or along y when `vertical`).
struct EverydayOpening {
  double wall, from, width;
  bool vertical = false;
};

// The workshop's openings: WORKSHOP_TOP (wall y 6.4), WORKSHOP_BOTTOM (y 4.0), the entrance (x 20).
const std::vector<EverydayOpening>& workshop_openings() {
  static const std::vector<EverydayOpening> o = {
      {6.4, 1.0, 0.9}, {6.4, 5.0, 0.9}, {6.4, 9.0, 0.8}, {6.4, 13.0, 1.4}, {6.4, 17.5, 0.9},
      {4.0, 1.0, 0.9}, {4.0, 5.0, 0.8}, {4.0, 8.0, 0.8}, {4.0, 11.0, 0.7}, {4.0, 14.0, 0.9},
      {4.0, 17.0, 1.0}, {20.0, 4.7, 0.9, true}};
  return o;
}

Point2 everyday_at(const EverydayOpening& o, double along, double across) {
  return o.vertical ? Point2(o.wall + across, along) : Point2(along, o.wall + across);
}

// The door object in the opening: it covers the opening's middle on the wall line, and its
// extent along the wall is the opening's, within a cell or two.
void expect_door_in(const Level& level, const EverydayOpening& o) {
  const Point2 mid = everyday_at(o, o.from + o.width / 2, 0.0);
  const Object* door = nullptr;
  for (const Object& obj : level.objects) {
    if (obj.class_name == "door" && obj.rect.contains(mid)) door = &obj;
  }
  ASSERT_NE(door, nullptr) << "no door at " << mid.transpose();
  const double lo = o.vertical ? door->rect.y_min_m : door->rect.x_min_m;
  const double hi = o.vertical ? door->rect.y_max_m : door->rect.x_max_m;
  EXPECT_NEAR(lo, o.from, 0.11) << mid.transpose();
  EXPECT_NEAR(hi, o.from + o.width, 0.11) << mid.transpose();
}

TEST(CadEveryday, WorkshopOnLayerZeroGivesItsTwelveRoomsNamedFromTheLabels) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  const CadImportResult& r = everyday("workshop.dxf");
  EXPECT_TRUE(r.summary.layers_guessed);
  EXPECT_EQ(r.summary.rooms, 12);
  EXPECT_EQ(r.summary.named_rooms, 12);
  const std::set<std::string> expected{"Paint shop", "Wood shop", "Metal shop", "Electronics", "Meeting room",
                                       "Corridor",   "Store",     "Tool room",  "Kitchen",     "WC",
                                       "Office",     "Plant room"};
  EXPECT_EQ(everyday_room_names(r), expected);
  bool said_so = false;
  for (const Diagnostic& d : r.warnings) {
    said_so = said_so || d.message.find("guessed") != std::string::npos;
    EXPECT_EQ(d.message.find("lies in no room"), std::string::npos) << d.message;
  }
  EXPECT_TRUE(said_so);
}

TEST(CadEveryday, WorkshopDoorSwingsBecomeDoorObjectsInTheirOpenings) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  const CadImportResult& r = everyday("workshop.dxf");
  const Level& level = r.map.levels.at(0);
  EXPECT_EQ(r.summary.doors, 12);
  EXPECT_EQ(r.summary.door_swings, 12);  // the double door counts once
  EXPECT_EQ(r.summary.doors_not_in_gap, 0);
  EXPECT_EQ(level.objects.size(), 12u);
  for (const EverydayOpening& o : workshop_openings()) expect_door_in(level, o);
  // Every door object came from an arc's handle (re-imports follow it).
  for (const CadImportedObject& o : r.source.objects) EXPECT_FALSE(o.source.empty());
}

TEST(CadEveryday, WorkshopOpeningsAndSwingsAreFreeNotWallWedges) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  const OccupancyGrid& g = everyday("workshop.dxf").map.levels.at(0).floor_plan.grid;
  for (const EverydayOpening& o : workshop_openings()) {
    // Across the whole wall (0.2 m) inside the opening: no wall cell.
    for (double a = o.from + 0.1; a <= o.from + o.width - 0.1; a += 0.05) {
      for (const double across : {-0.075, -0.025, 0.025, 0.075}) {
        const Point2 p = everyday_at(o, a, across);
        EXPECT_NE(test::state_at(g, p.x(), p.y()), CellState::kOccupied) << p.transpose();
      }
    }
    // The wall goes on beside the opening (the test can fail).
    const Point2 wall = everyday_at(o, o.from - 0.3, 0.0);
    EXPECT_EQ(test::state_at(g, wall.x(), wall.y()), CellState::kOccupied) << wall.transpose();
  }
  // Inside swings: the Paint shop's 90 degree swing (hinge (1.0, 6.5), into +y, r 0.9) and the
  // Wood shop's 30 degree one (hinge (5.9, 6.3), into -y): their wedge and arc are free.
  EXPECT_EQ(test::state_at(g, 1.3, 6.8), CellState::kFree);
  EXPECT_EQ(test::state_at(g, 1.0 + 0.9 * std::cos(0.785), 6.5 + 0.9 * std::sin(0.785)), CellState::kFree);
  EXPECT_EQ(test::state_at(g, 5.9 - 0.6, 6.3 - 0.1), CellState::kFree);
}

TEST(CadEveryday, AreaLabelsAreRoomPropertiesAndNumbersNameNothing) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  const CadImportResult& r = everyday("workshop.dxf");
  std::map<std::string, CadImportedRoom> by_name;
  for (const CadImportedRoom& room : r.source.rooms) by_name[room.name] = room;
  ASSERT_TRUE(by_name["Paint shop"].area_m2.has_value());
  EXPECT_NEAR(*by_name["Paint shop"].area_m2, 16.0, 1e-9);
  ASSERT_TRUE(by_name["WC"].area_m2.has_value());  // "4,5 m²": decimal comma, UTF-8 superscript
  EXPECT_NEAR(*by_name["WC"].area_m2, 4.5, 1e-9);
  EXPECT_EQ(by_name["WC"].area_text, "4,5 m²");
  ASSERT_TRUE(by_name["Kitchen"].area_m2.has_value());
  EXPECT_NEAR(*by_name["Kitchen"].area_m2, 12.5, 1e-9);
  EXPECT_FALSE(by_name["Office"].area_m2.has_value());
  EXPECT_EQ(r.summary.rooms_with_area, 5);
  EXPECT_EQ(r.summary.not_name_labels, 3);  // room numbers 101, 102 and the dimension 4000
  // The record goes into the map and comes back.
  const std::optional<CadSourceRecord> record = read_cad_source(r.map);
  ASSERT_TRUE(record.has_value());
  bool found = false;
  for (const CadImportedRoom& room : record->rooms) found = found || (room.name == "WC" && room.area_m2 == 4.5);
  EXPECT_TRUE(found);
}

TEST(CadEveryday, RefitWithGermanLayersGivesItsRoomsAndTheDoorOnDoorsWindowsIsADoor) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  const CadImportResult& r = everyday("refit.dxf");
  EXPECT_TRUE(r.summary.layers_guessed);
  const std::set<std::string> expected{"Büro", "Besprechung", "Flur", "Küche", "Lager", "WC"};
  EXPECT_EQ(everyday_room_names(r), expected);
  EXPECT_EQ(r.summary.doors, 5);
  EXPECT_EQ(r.summary.door_swings, 4);
  EXPECT_EQ(r.summary.doors_not_in_gap, 0);
  EXPECT_EQ(r.summary.rooms_with_area, 0);
  const Level& level = r.map.levels.at(0);
  for (const EverydayOpening& o : std::vector<EverydayOpening>{
           {0.0, 1.0, 0.9}, {4.0, 1.0, 0.9}, {4.0, 4.5, 0.9}, {4.0, 8.0, 0.9}, {4.0, 10.5, 0.8}})
    expect_door_in(level, o);
  // The windows on Doors/Windows are walls: the y = 8 wall is closed at x 2..4.
  EXPECT_EQ(test::state_at(level.floor_plan.grid, 3.0, 8.0), CellState::kOccupied);
}

TEST(CadEveryday, DanishNamesFromCodePage1252AndUnicodeEscapesComeThroughIntact) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  const CadImportResult& r = everyday("hjem.dxf");
  EXPECT_EQ(everyday_room_names(r), (std::set<std::string>{"Køkken", "Fællesrum"}));
  EXPECT_EQ(r.summary.doors, 2);
  EXPECT_EQ(r.summary.door_swings, 2);
  EXPECT_EQ(r.summary.rooms_with_area, 1);
  const CadDrawing d = read_cad_drawing(cad_drawings_dir() / "hjem.dxf");
  std::set<std::string> layers;
  for (const CadLayerInfo& l : d.layers) layers.insert(l.name);
  EXPECT_EQ(layers, (std::set<std::string>{"Døre", "Tekst", "Vægge"}));
  for (const CadImportedRoom& room : r.source.rooms) {
    if (room.name != "Køkken") continue;
    ASSERT_TRUE(room.area_m2.has_value());
    EXPECT_NEAR(*room.area_m2, 12.5, 1e-9);
    EXPECT_EQ(room.area_text, "12,5 m²");
  }
}

TEST(CadEveryday, LayerFlagsOverrideTheGuesses) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  CadOptionFlags f;
  f.wall_layers = "NO-SUCH-LAYER";
  try {
    (void)new_map_from_cad(cad_drawings_dir() / "workshop.dxf", import_options_from_flags(f, {}));
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no walls"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("NO-SUCH-LAYER"), std::string::npos) << e.what();
  }
  // Layer 0 given by hand: its TEXT still names the rooms (roles per entity), nothing guessed.
  f.wall_layers = "0";
  f.label_layers = "0";
  const CadImportResult by_hand = new_map_from_cad(cad_drawings_dir() / "workshop.dxf", import_options_from_flags(f, {}));
  EXPECT_FALSE(by_hand.summary.layers_guessed);
  EXPECT_EQ(by_hand.summary.rooms, 12);
  EXPECT_EQ(by_hand.summary.named_rooms, 12);
  // Refit with only Doors/Windows as walls: the walls enclose nothing, and no guess steps in.
  CadOptionFlags only_doors;
  only_doors.wall_layers = "Doors*";
  const CadImportResult forced =
      new_map_from_cad(cad_drawings_dir() / "refit.dxf", import_options_from_flags(only_doors, {}));
  EXPECT_FALSE(forced.summary.layers_guessed);
  EXPECT_EQ(forced.summary.rooms, 0);
  EXPECT_EQ(forced.source.options.at("guess_layers"), false);
}

TEST(CadEveryday, LayerListingShowsTheGuessedRoleAndWhy) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  const auto workshop = layers_json(read_cad_drawing(cad_drawings_dir() / "workshop.dxf"), CadLayerPatterns{});
  EXPECT_EQ(workshop.at("roles_from"), "guess");
  ASSERT_EQ(workshop.at("layers").size(), 1u);
  const auto& zero = workshop.at("layers")[0];
  EXPECT_EQ(zero.at("role"), "walls");
  const std::string why = zero.at("why");
  EXPECT_NE(why.find("guessed: contents:"), std::string::npos) << why;
  EXPECT_NE(why.find("12 door swings"), std::string::npos) << why;  // the double door counts once
  const auto refit = layers_json(read_cad_drawing(cad_drawings_dir() / "refit.dxf"), CadLayerPatterns{});
  EXPECT_EQ(refit.at("roles_from"), "patterns");  // the patterns find walls (on Doors/Windows)
  std::map<std::string, nlohmann::ordered_json> by_name;
  for (const auto& l : refit.at("layers")) by_name[l.at("name")] = l;
  EXPECT_EQ(by_name["Wand (neu)"].at("role"), "-");
  EXPECT_EQ(by_name["Wand (neu)"].at("guess").at("role"), "walls");
  EXPECT_NE(by_name["Wand (neu)"].at("guess").at("reason").get<std::string>().find("'wand' (wall)"), std::string::npos);
  EXPECT_EQ(by_name["Base"].at("guess").at("role"), "walls");
  EXPECT_EQ(by_name["Beschriftung"].at("guess").at("role"), "labels");
  EXPECT_EQ(by_name["Doors/Windows"].at("role"), "walls");
  EXPECT_EQ(by_name["Doors/Windows"].at("doors_too"), true);
  EXPECT_EQ(by_name["Doors/Windows"].at("why"), "matches *WINDOW* (--wall-layers)");
}

TEST(CadEverydayCli, LayersAndImportOfAWorkshopOnLayerZero) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  test::TempDir dir;
  const std::string drawing = test::shell_quote(cad_drawings_dir() / "workshop.dxf");
  const auto layers = test::run_floorcue("cad layers " + drawing);
  ASSERT_EQ(layers.exit_code, 0) << layers.err;
  EXPECT_NE(layers.out.find("roles: guessed"), std::string::npos) << layers.out;
  EXPECT_NE(layers.out.find("guessed: contents: 121 straight lines"), std::string::npos) << layers.out;
  const auto import = test::run_floorcue("cad import " + drawing + " -o " +
                                         test::shell_quote(dir / "workshop.floorcue.json"));
  ASSERT_EQ(import.exit_code, 0) << import.err;
  EXPECT_NE(import.err.find("12 rooms (12 named"), std::string::npos) << import.err;
  EXPECT_NE(import.err.find("12 doors (12 drawn as swings)"), std::string::npos) << import.err;
  EXPECT_NE(import.err.find("layer roles guessed"), std::string::npos) << import.err;
  // A layer flag turns the guess off: the same drawing then has no walls, and says so.
  const auto flagged = test::run_floorcue("cad import " + drawing + " -o " +
                                          test::shell_quote(dir / "other.floorcue.json") + " --wall-layers A-WALL");
  EXPECT_EQ(flagged.exit_code, 2);
  EXPECT_NE(flagged.err.find("no walls"), std::string::npos) << flagged.err;
}

}  // namespace
}  // namespace floorcue
