// The ezdxf drawings of tests/data/cad/make_drawings.py, read through GDAL and imported. Every
// expected cell, rectangle and name is derived from the coordinates documented in that script.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "core/cad/cad_import.hpp"
#include "core/cad/cad_reader.hpp"
#include "core/common/error.hpp"
#include "tests/core/cad/cad_test_support.hpp"

namespace floorcue {
namespace {

using test::cad_drawings_dir;

CadImportOptions office_options() {
  CadImportOptions o;
  o.resolution_m_per_px = 0.1;
  o.block_classes = {{"SINK*", "sink"}, {"WB*", "whiteboard"}};
  return o;
}

const CadImportResult& office(const std::string& file) {
  static std::map<std::string, CadImportResult> cache;
  auto it = cache.find(file);
  if (it == cache.end()) it = cache.emplace(file, new_map_from_cad(cad_drawings_dir() / file, office_options())).first;
  return it->second;
}

void expect_rect(const Rect& r, double x0, double y0, double x1, double y1) {
  EXPECT_NEAR(r.x_min_m, x0, 1e-6);
  EXPECT_NEAR(r.y_min_m, y0, 1e-6);
  EXPECT_NEAR(r.x_max_m, x1, 1e-6);
  EXPECT_NEAR(r.y_max_m, y1, 1e-6);
}

TEST(CadDrawings, OfficeGridKeepsDrawingCoordinatesWithAMargin) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  const CadImportResult& r = office("office_mm.dxf");
  const OccupancyGrid& g = r.map.levels.at(0).floor_plan.grid;
  // Walls reach x -0.1..10.1, y -0.1..6.1 (0.2 m wide exterior); 1 m margin; the title block at
  // x 20..30 is on an ignored layer and does not widen the grid.
  EXPECT_NEAR(g.origin_m().x(), -1.1, 1e-9);
  EXPECT_NEAR(g.origin_m().y(), -1.1, 1e-9);
  EXPECT_EQ(g.width_px(), 122);
  EXPECT_EQ(g.height_px(), 82);
  EXPECT_EQ(r.summary.units, "mm");
  EXPECT_EQ(r.summary.units_source, "$INSUNITS");
}

TEST(CadDrawings, OfficeWallsWithWidthsAreOccupiedInsideFreeOutsideUnknown) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  const OccupancyGrid& g = office("office_mm.dxf").map.levels.at(0).floor_plan.grid;
  // Exterior LWPOLYLINE, width 0.2 around y = 0: cells centred at y -0.05 and 0.05.
  EXPECT_EQ(test::state_at(g, 5.0, 0.05), CellState::kOccupied);
  EXPECT_EQ(test::state_at(g, 5.0, -0.05), CellState::kOccupied);
  EXPECT_EQ(test::state_at(g, 5.0, 0.15), CellState::kFree);
  EXPECT_EQ(test::state_at(g, 5.0, -0.15), CellState::kUnknown);
  EXPECT_EQ(test::state_at(g, 0.05, 3.0), CellState::kOccupied);
  EXPECT_EQ(test::state_at(g, -0.05, -0.05), CellState::kOccupied);  // the round join at the corner
  // The entrance opening x 1.0..1.9: free, also in the wall's rows; the wall ends beside it.
  EXPECT_EQ(test::state_at(g, 1.45, 0.05), CellState::kFree);
  EXPECT_EQ(test::state_at(g, 1.45, -0.05), CellState::kFree);
  EXPECT_EQ(test::state_at(g, 1.45, -0.15), CellState::kUnknown);
  EXPECT_EQ(test::state_at(g, 0.95, 0.05), CellState::kOccupied);
  EXPECT_EQ(test::state_at(g, 1.95, 0.05), CellState::kOccupied);
  // Hairline LINE at x 4.05 (the middle of column 4.0..4.1), open at y 2.0..2.9.
  EXPECT_EQ(test::state_at(g, 4.05, 1.0), CellState::kOccupied);
  EXPECT_EQ(test::state_at(g, 3.95, 1.0), CellState::kFree);
  EXPECT_EQ(test::state_at(g, 4.15, 1.0), CellState::kFree);
  EXPECT_EQ(test::state_at(g, 4.05, 1.95), CellState::kOccupied);
  EXPECT_EQ(test::state_at(g, 4.05, 2.05), CellState::kFree);
  EXPECT_EQ(test::state_at(g, 4.05, 2.85), CellState::kFree);
  EXPECT_EQ(test::state_at(g, 4.05, 2.95), CellState::kOccupied);
  // Interior LWPOLYLINE width 0.2 at y 3.0, open at x 6.0..6.9.
  EXPECT_EQ(test::state_at(g, 8.0, 2.95), CellState::kOccupied);
  EXPECT_EQ(test::state_at(g, 8.0, 3.05), CellState::kOccupied);
  EXPECT_EQ(test::state_at(g, 8.0, 2.85), CellState::kFree);
  EXPECT_EQ(test::state_at(g, 8.0, 3.15), CellState::kFree);
  EXPECT_EQ(test::state_at(g, 5.95, 3.05), CellState::kOccupied);
  EXPECT_EQ(test::state_at(g, 6.05, 3.05), CellState::kFree);
  EXPECT_EQ(test::state_at(g, 6.85, 3.05), CellState::kFree);
  EXPECT_EQ(test::state_at(g, 6.95, 3.05), CellState::kOccupied);
}

TEST(CadDrawings, OfficeArcsBulgesAndHatchesAreRasterizedByTheRules) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  const OccupancyGrid& g = office("office_mm.dxf").map.levels.at(0).floor_plan.grid;
  // ARC centre (8, 1.5), r 0.55, upper half: its top (8.0, 2.05) crosses the cells on both sides
  // of x = 8.0 in row 2.0..2.1; it starts at (8.55, 1.5) going up.
  EXPECT_EQ(test::state_at(g, 7.95, 2.05), CellState::kOccupied);
  EXPECT_EQ(test::state_at(g, 8.05, 2.05), CellState::kOccupied);
  EXPECT_EQ(test::state_at(g, 8.05, 1.95), CellState::kFree);
  EXPECT_EQ(test::state_at(g, 8.55, 1.55), CellState::kOccupied);
  EXPECT_EQ(test::state_at(g, 8.55, 1.45), CellState::kFree);
  EXPECT_EQ(test::state_at(g, 8.0, 1.55), CellState::kFree);
  // Bulge polyline (2, 5) -> (3, 5) through (2.5, 4.5), width 0.1: the centre (2.45, 4.55) is
  // 0.047 m from the arc, (2.45, 4.45) 0.052 m.
  EXPECT_EQ(test::state_at(g, 2.45, 4.55), CellState::kOccupied);
  EXPECT_EQ(test::state_at(g, 2.55, 4.55), CellState::kOccupied);
  EXPECT_EQ(test::state_at(g, 2.45, 4.45), CellState::kFree);
  EXPECT_EQ(test::state_at(g, 2.5, 4.8), CellState::kFree);
  // Hatched column x 5.0..5.4, y 1.0..1.4 on A-WALL-PATT: exactly its 4 x 4 cells.
  for (double x = 5.05; x < 5.4; x += 0.1)
    for (double y = 1.05; y < 1.4; y += 0.1)
      EXPECT_EQ(test::state_at(g, x, y), CellState::kOccupied) << x << " " << y;
  EXPECT_EQ(test::state_at(g, 4.95, 1.2), CellState::kFree);
  EXPECT_EQ(test::state_at(g, 5.45, 1.2), CellState::kFree);
  EXPECT_EQ(test::state_at(g, 5.2, 0.95), CellState::kFree);
  EXPECT_EQ(test::state_at(g, 5.2, 1.45), CellState::kFree);
}

TEST(CadDrawings, AnnotationsOtherLayersHatchesAndBlocksAreNotWalls) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  const OccupancyGrid& g = office("office_mm.dxf").map.levels.at(0).floor_plan.grid;
  // The dimension drawn ON A-WALL along y 5.5, x 5..9.
  for (double x = 5.05; x < 9.0; x += 0.5) {
    EXPECT_EQ(test::state_at(g, x, 5.45), CellState::kFree) << x;
    EXPECT_EQ(test::state_at(g, x, 5.55), CellState::kFree) << x;
  }
  EXPECT_EQ(test::state_at(g, 9.0, 0.5), CellState::kFree);   // floor hatch on A-FLOR-PATT
  EXPECT_EQ(test::state_at(g, 2.25, 2.0), CellState::kFree);  // the CHAIR block's circle, r 0.25 at (2, 2)
  EXPECT_EQ(test::state_at(g, 6.3, 0.2), CellState::kFree);   // the sink's outline
  // the entrance door leaf (on A-WALL via its block)
  EXPECT_EQ(test::state_at(g, 1.0, 0.45), CellState::kFree);
}

TEST(CadDrawings, DoorObjectsSitInTheirWallOpenings) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  const CadImportResult& r = office("office_mm.dxf");
  const Level& level = r.map.levels.at(0);
  ASSERT_EQ(level.objects.size(), 5u);
  EXPECT_EQ(r.summary.doors, 3);
  EXPECT_EQ(r.summary.doors_not_in_gap, 0);
  // Entrance (a door by its block name, inserted on A-WALL): x 1.0..1.9 in the 0.2 m wall.
  EXPECT_EQ(level.objects[0].class_name, "door");
  expect_rect(level.objects[0].rect, 1.0, -0.1, 1.9, 0.1);
  // Door 1, rotated 90 degrees, in the hairline wall's column.
  expect_rect(level.objects[1].rect, 4.0, 2.0, 4.1, 2.9);
  // Door 2 in the 0.2 m wall at y 3.0.
  expect_rect(level.objects[2].rect, 6.0, 2.9, 6.9, 3.1);
  // Fixtures from the block class mapping, at their block outlines; CHAIR is not mapped.
  EXPECT_EQ(level.objects[3].class_name, "whiteboard");
  expect_rect(level.objects[3].rect, 5.0, 5.8, 7.4, 5.85);
  EXPECT_EQ(level.objects[4].class_name, "sink");
  expect_rect(level.objects[4].rect, 6.0, 0.2, 6.6, 0.6);
}

TEST(CadDrawings, RoomsAreCutAtDoorsAndNamedFromTextAndMText) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  const CadImportResult& r = office("office_mm.dxf");
  const Level& level = r.map.levels.at(0);
  ASSERT_EQ(level.rooms.size(), 3u);
  EXPECT_EQ(level.rooms[0].name, "Reception");  // TEXT on A-AREA-IDEN
  EXPECT_EQ(level.rooms[0].category, "reception");
  EXPECT_EQ(level.rooms[1].name, "Office 1");   // MTEXT "Office\P1" on ROOM-NAMES
  EXPECT_EQ(level.rooms[1].category, "office");
  EXPECT_EQ(level.rooms[2].name, "Kitchen");    // TEXT on A-FLOR-IDEN
  EXPECT_EQ(level.rooms[2].category, "kitchen");
  // Regions: the free cells between the walls' faces.
  const Rect left = bounding_box(level.rooms[0].region);
  expect_rect(left, 0.1, 0.1, 4.0, 5.9);
  expect_rect(bounding_box(level.rooms[1].region), 4.1, 3.1, 9.9, 5.9);
  expect_rect(bounding_box(level.rooms[2].region), 4.1, 0.1, 9.9, 2.9);
  // "Do not scale" on NOTES and the dimension's text name nothing.
  EXPECT_EQ(r.summary.named_rooms, 3);
  for (const Diagnostic& d : r.warnings) EXPECT_NE(d.severity, Severity::kWarning) << d.message;
}

TEST(CadDrawings, MillimetreAndMetreDrawingsGiveTheSameMap) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  const CadImportResult& mm = office("office_mm.dxf");
  const CadImportResult& m = office("office_m.dxf");
  EXPECT_EQ(m.summary.units, "m");
  const OccupancyGrid& a = mm.map.levels.at(0).floor_plan.grid;
  const OccupancyGrid& b = m.map.levels.at(0).floor_plan.grid;
  ASSERT_EQ(a.width_px(), b.width_px());
  ASSERT_EQ(a.height_px(), b.height_px());
  EXPECT_NEAR((a.origin_m() - b.origin_m()).norm(), 0.0, 1e-9);
  int differ = 0;
  for (size_t i = 0; i < a.values().size(); ++i) differ += a.values()[i] != b.values()[i];
  EXPECT_EQ(differ, 0);
  ASSERT_EQ(mm.map.levels[0].objects.size(), m.map.levels[0].objects.size());
  for (size_t i = 0; i < m.map.levels[0].objects.size(); ++i) {
    const Rect& r = mm.map.levels[0].objects[i].rect;
    expect_rect(m.map.levels[0].objects[i].rect, r.x_min_m, r.y_min_m, r.x_max_m, r.y_max_m);
  }
  ASSERT_EQ(mm.map.levels[0].rooms.size(), m.map.levels[0].rooms.size());
  for (size_t i = 0; i < m.map.levels[0].rooms.size(); ++i) {
    EXPECT_EQ(mm.map.levels[0].rooms[i].name, m.map.levels[0].rooms[i].name);
  }
}

TEST(CadDrawings, LayersAreListedWithCountsTypesAndRoles) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  const CadDrawing d = read_cad_drawing(cad_drawings_dir() / "office_mm.dxf");
  EXPECT_EQ(d.format, "DXF");
  ASSERT_TRUE(d.insunits.has_value());
  EXPECT_EQ(*d.insunits, 4);
  std::map<std::string, std::map<std::string, int>> layers;
  for (const CadLayerInfo& l : d.layers) layers[l.name] = l.counts;
  const std::map<std::string, int> walls{{"LINE", 2}, {"POLYLINE", 4}, {"ARC", 1}, {"INSERT", 1}, {"DIMENSION", 1}};
  EXPECT_EQ(layers["A-WALL"], walls);
  EXPECT_EQ(layers["A-DOOR"], (std::map<std::string, int>{{"INSERT", 2}}));
  EXPECT_EQ(layers["A-WALL-PATT"], (std::map<std::string, int>{{"HATCH", 1}}));
  EXPECT_EQ(layers["ROOM-NAMES"], (std::map<std::string, int>{{"MTEXT", 1}}));
  const CadLayerPatterns p;
  EXPECT_EQ(layer_role(p, "A-WALL-PATT"), CadLayerRole::kWall);
  EXPECT_EQ(layer_role(p, "A-ANNO-TTLB"), CadLayerRole::kIgnored);
  EXPECT_EQ(layer_role(p, "A-FLOR-PATT"), CadLayerRole::kUnused);
}

TEST(CadDrawings, UnitlessDrawingNeedsUnitsAndTakesThemFromTheOptions) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  try {
    (void)new_map_from_cad(cad_drawings_dir() / "no_units.dxf");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no_units.dxf"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("$INSUNITS is 0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--units"), std::string::npos) << e.what();
  }
  CadImportOptions o;
  o.units = CadUnits::kMetre;
  const CadImportResult r = new_map_from_cad(cad_drawings_dir() / "no_units.dxf", o);
  ASSERT_EQ(r.map.levels[0].rooms.size(), 1u);
  // A closed 4 x 3 m hairline square: (4 m / 0.05 - 1) x (3 m / 0.05 - 1) free cells inside.
  const std::vector<int8_t>& cells = r.map.levels[0].floor_plan.grid.values();
  EXPECT_EQ(std::count(cells.begin(), cells.end(), int8_t{0}), 79 * 59);
}

TEST(CadDrawings, DrawingWithoutWallLayersSaysWhichLayersItHas) {
  FLOORCUE_REQUIRE_EZDXF_DRAWINGS();
  try {
    (void)new_map_from_cad(cad_drawings_dir() / "no_walls.dxf");
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no walls"), std::string::npos) << what;
    EXPECT_NE(what.find("TEXT (1)"), std::string::npos) << what;
    EXPECT_NE(what.find("A-WALL*"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace floorcue
