// Door swings drawn without blocks, label text that is not a name, and the words of layer names:
// on drawings built by hand here (no GDAL, no ezdxf), so these run in every build.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/cad/cad_doors.hpp"
#include "core/cad/cad_layers.hpp"
#include "core/cad/cad_rooms.hpp"

namespace floorcue {
namespace {

constexpr double kSwingTestPi = 3.14159265358979323846;

CadEntity swing_test_line(Point2 a, Point2 b) {
  CadEntity e;
  e.layer = "0";
  e.type = CadEntityType::kLine;
  e.paths = {{a, b}};
  return e;
}

// An ARC as GDAL gives it: tessellated in 4 degree steps (and its end), from a0 to a1 (degrees, ccw).
CadEntity swing_test_arc(Point2 c, double r, double a0, double a1, const std::string& handle) {
  CadEntity e;
  e.layer = "0";
  e.type = CadEntityType::kArc;
  e.handle = handle;
  CadPath p;
  for (double a = a0; a < a1; a += 4.0) p.emplace_back(c + r * Point2(std::cos(a * kSwingTestPi / 180), std::sin(a * kSwingTestPi / 180)));
  p.emplace_back(c + r * Point2(std::cos(a1 * kSwingTestPi / 180), std::sin(a1 * kSwingTestPi / 180)));
  e.paths = {p};
  return e;
}

// A hairline wall along y = 0 from x -3 to 5 with an opening x 0..0.9, and a door hinged at
// `hinge_x` (0 or 0.9) opening to `side` (+1 = +y) by `angle` degrees, leaf drawn or not.
struct SwingScene {
  std::vector<CadEntity> entities;
  std::vector<const CadEntity*> pointers() const {
    std::vector<const CadEntity*> out;
    for (const CadEntity& e : entities) out.push_back(&e);
    return out;
  }
};

SwingScene swing_scene(double hinge_x, int side, double angle, bool leaf) {
  SwingScene s;
  s.entities.push_back(swing_test_line({-3, 0}, {0, 0}));
  s.entities.push_back(swing_test_line({0.9, 0}, {5, 0}));
  const double r = 0.9;
  const double closed = hinge_x == 0.0 ? 0.0 : 180.0;
  const double turn = (hinge_x == 0.0 ? 1.0 : -1.0) * side * angle;  // ccw positive
  const double open = closed + turn;
  const Point2 h(hinge_x, 0);
  s.entities.push_back(swing_test_arc(h, r, std::min(closed, open), std::max(closed, open), "A1"));
  if (leaf) {
    s.entities.push_back(swing_test_line(h, h + r * Point2(std::cos(open * kSwingTestPi / 180), std::sin(open * kSwingTestPi / 180))));
  }
  return s;
}

TEST(CadDoorSwings, ArcHingedOnAWallEndWithItsLeafIsADoorAtAnyAngleAndSide) {
  for (const double hinge_x : {0.0, 0.9}) {
    for (const int side : {+1, -1}) {
      for (const double angle : {15.0, 30.0, 90.0}) {
        const SwingScene s = swing_scene(hinge_x, side, angle, true);
        const std::vector<CadDoorSwing> doors = find_door_swings(s.pointers(), 1.0);
        ASSERT_EQ(doors.size(), 1u) << hinge_x << " " << side << " " << angle;
        const CadDoorSwing& d = doors[0];
        EXPECT_NEAR(d.hinge_m.x(), hinge_x, 1e-6);
        EXPECT_NEAR(d.jamb_m.x(), 0.9 - hinge_x, 1e-6);  // the other wall end
        EXPECT_NEAR(d.jamb_m.y(), 0.0, 1e-6);
        EXPECT_TRUE(d.jamb_found);
        EXPECT_NEAR(d.radius_m, 0.9, 1e-6);
        EXPECT_NEAR(d.sweep_deg, angle, 0.5);
        EXPECT_EQ(d.handle, "A1");
        EXPECT_EQ(d.pieces.size(), 2u);  // the arc and the leaf, not the walls
      }
    }
  }
}

TEST(CadDoorSwings, WithoutALeafTheWallEndTellsTheClosingEnd) {
  const SwingScene s = swing_scene(0.0, -1, 30.0, false);
  const std::vector<CadDoorSwing> doors = find_door_swings(s.pointers(), 1.0);
  ASSERT_EQ(doors.size(), 1u);
  EXPECT_NEAR(doors[0].jamb_m.x(), 0.9, 1e-6);
  EXPECT_EQ(doors[0].pieces.size(), 1u);
}

TEST(CadDoorSwings, DrawnInMillimetresTheRadiusIsInMetres) {
  SwingScene s = swing_scene(0.0, 1, 90.0, true);
  for (CadEntity& e : s.entities)
    for (CadPath& p : e.paths)
      for (Point2& q : p) q *= 1000.0;
  const std::vector<CadDoorSwing> doors = find_door_swings(s.pointers(), 0.001);
  ASSERT_EQ(doors.size(), 1u);
  EXPECT_NEAR(doors[0].radius_m, 0.9, 1e-6);
  EXPECT_NEAR(doors[0].jamb_m.x(), 0.9, 1e-6);
}

TEST(CadDoorSwings, TwoLeavesClosingOnEachOtherAreOneDoubleDoor) {
  SwingScene s;
  s.entities.push_back(swing_test_line({-3, 0}, {0, 0}));
  s.entities.push_back(swing_test_line({1.4, 0}, {5, 0}));
  s.entities.push_back(swing_test_arc({0, 0}, 0.7, 0, 90, "L"));
  s.entities.push_back(swing_test_line({0, 0}, {0, 0.7}));
  s.entities.push_back(swing_test_arc({1.4, 0}, 0.7, 90, 180, "R"));
  s.entities.push_back(swing_test_line({1.4, 0}, {1.4, 0.7}));
  const std::vector<CadDoorSwing> doors = find_door_swings(s.pointers(), 1.0);
  ASSERT_EQ(doors.size(), 1u);
  EXPECT_TRUE(doors[0].double_door);
  EXPECT_NEAR(std::abs(doors[0].jamb_m.x() - doors[0].hinge_m.x()), 1.4, 1e-6);
  EXPECT_EQ(doors[0].pieces.size(), 4u);
}

TEST(CadDoorSwings, ArcsThatAreNoDoorsAreLeftAlone) {
  // Not at a wall end: a curved wall piece in the middle of the room.
  SwingScene free_arc;
  free_arc.entities.push_back(swing_test_line({-3, 0}, {0, 0}));
  free_arc.entities.push_back(swing_test_arc({2, 2}, 0.9, 0, 60, "F"));
  EXPECT_TRUE(find_door_swings(free_arc.pointers(), 1.0).empty());
  // A half circle on a wall end (a bay, a column): wider than a swing.
  SwingScene half = swing_scene(0.0, 1, 90.0, true);
  half.entities[2] = swing_test_arc({0, 0}, 0.9, 0, 180, "H");
  EXPECT_TRUE(find_door_swings(half.pointers(), 1.0).empty());
  // Too big for a door: a 3 m arc.
  SwingScene big;
  big.entities.push_back(swing_test_line({-3, 0}, {0, 0}));
  big.entities.push_back(swing_test_line({3, 0}, {5, 0}));
  big.entities.push_back(swing_test_arc({0, 0}, 3.0, 0, 90, "B"));
  big.entities.push_back(swing_test_line({0, 0}, {0, 3}));
  EXPECT_TRUE(find_door_swings(big.pointers(), 1.0).empty());
  // In a block: a door block's own swing is the block's business.
  SwingScene block = swing_scene(0.0, 1, 90.0, true);
  for (CadEntity& e : block.entities) e.in_block = true;
  EXPECT_TRUE(find_door_swings(block.pointers(), 1.0).empty());
}

TEST(CadDoorSwings, DegenerateArcsAndNanCoordinatesAreNoDoorsAndNoCrash) {
  SwingScene s = swing_scene(0.0, 1, 90.0, true);
  CadEntity point_arc = swing_test_arc({0, 0}, 0.0, 0, 90, "P");  // radius 0: every point the same
  CadEntity nan_arc = swing_test_arc({0, 0}, 0.9, 0, 90, "N");
  nan_arc.paths[0][1] = Point2(std::nan(""), 0.0);
  CadEntity nan_line = swing_test_line({std::nan(""), 0}, {1, std::nan("")});
  s.entities.push_back(point_arc);
  s.entities.push_back(nan_arc);
  s.entities.push_back(nan_line);
  const std::vector<CadDoorSwing> doors = find_door_swings(s.pointers(), 1.0);
  EXPECT_EQ(doors.size(), 1u);  // the real one only
  CadDrawing d;
  d.entities = s.entities;
  d.layers = {{"0", {{"LINE", 4}, {"ARC", 3}}}};
  const std::vector<CadLayerGuess> g = guess_layer_roles(d, 1.0, CadLayerPatterns{});
  ASSERT_EQ(g.size(), 1u);
  EXPECT_FALSE(g[0].reason.empty());
}

TEST(CadLabelText, AreasAreReadNumbersAndDimensionsNameNothing) {
  EXPECT_EQ(read_label_text("Kitchen").name, "Kitchen");
  EXPECT_FALSE(read_label_text("Kitchen").area_m2.has_value());
  for (const char* area : {"60 m2", "60m2", "60 m²", "60 M2", "A = 60 m²", "Fläche: 60,0 m²", "60 qm", "60 sqm"}) {
    const CadLabelText t = read_label_text(area);
    EXPECT_EQ(t.name, "") << area;
    ASSERT_TRUE(t.area_m2.has_value()) << area;
    EXPECT_NEAR(*t.area_m2, 60.0, 1e-9) << area;
    EXPECT_EQ(t.area_text, area);
  }
  EXPECT_NEAR(*read_label_text("12,5 m²").area_m2, 12.5, 1e-9);
  EXPECT_NEAR(*read_label_text("4.5 m2").area_m2, 4.5, 1e-9);
  EXPECT_NEAR(*read_label_text("100 sq ft").area_m2, 9.290304, 1e-9);
  for (const char* number : {"104", "4000", "3,20", "1.04", "2.40 m", "+0.00"}) {
    const CadLabelText t = read_label_text(number);
    EXPECT_EQ(t.name, "") << number;
    EXPECT_FALSE(t.area_m2.has_value()) << number;
  }
  // A name with its area in one MTEXT; a number beside a name is part of it.
  const CadLabelText both = read_label_text("Küche\n12,5 m²");
  EXPECT_EQ(both.name, "Küche");
  EXPECT_NEAR(*both.area_m2, 12.5, 1e-9);
  EXPECT_EQ(read_label_text("Office\n1").name, "Office\n1");
  EXPECT_EQ(read_label_text("Room 2").name, "Room 2");
  EXPECT_EQ(read_label_text("m2 store").name, "m2 store");
}

TEST(CadLayerGuess, LayerNamesInSeveralLanguagesSayWhatTheyHold) {
  const auto kind = [](const std::string& layer) {
    const std::vector<CadLayerWord> w = layer_name_words(layer);
    std::string out;
    for (const CadLayerWord& x : w) out += (out.empty() ? "" : "+") + x.kind;
    return out;
  };
  for (const char* wall : {"Wand (neu)", "Innenwand", "WÄNDE", "Mauerwerk", "mur", "Muros", "muur", "Vægge",
                           "vägg", "A-WALL"})
    EXPECT_EQ(kind(wall), "wall") << wall;
  for (const char* door : {"Tür", "TUEREN", "porte", "Puertas", "Døre", "dörrar", "deuren", "A-DOOR"})
    EXPECT_EQ(kind(door), "door") << door;
  EXPECT_EQ(kind("Doors/Windows"), "door+window");
  EXPECT_EQ(kind("Fenster"), "window");
  EXPECT_EQ(kind("Beschriftung"), "label");
  EXPECT_EQ(kind("Raumnamen"), "label");
  EXPECT_EQ(kind("Möbel"), "other");
  EXPECT_EQ(kind("Corridor"), "");  // "dor" is no door word
  EXPECT_EQ(kind("Base"), "");
  EXPECT_EQ(kind("0"), "");
}

TEST(CadLayerGuess, ContentsMakeWallsDoorsAndLabelsAndNamesWin) {
  CadDrawing d;
  // Layer "0": a closed 6 x 4 m room of four lines, with a door swing on its wall end.
  d.entities.push_back(swing_test_line({0, 0}, {6, 0}));
  d.entities.push_back(swing_test_line({6, 0}, {6, 4}));
  d.entities.push_back(swing_test_line({6, 4}, {0, 4}));
  d.entities.push_back(swing_test_line({0, 4}, {0, 0.9}));
  d.entities.push_back(swing_test_arc({0, 0.9}, 0.9, 270, 300, "S"));
  CadEntity text;
  text.layer = "Info";
  text.type = CadEntityType::kText;
  text.text = "Office";
  d.entities.push_back(text);
  CadEntity furniture = swing_test_line({1, 1}, {2, 1});
  furniture.layer = "Möbel";
  d.entities.push_back(furniture);
  d.layers = {{"0", {{"LINE", 4}, {"ARC", 1}}}, {"Möbel", {{"LINE", 1}}}, {"Info", {{"TEXT", 1}}}};
  const std::vector<CadLayerGuess> g = guess_layer_roles(d, 1.0, CadLayerPatterns{});
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0].role, CadLayerRole::kWall);
  EXPECT_NE(g[0].reason.find("4 straight lines"), std::string::npos) << g[0].reason;
  EXPECT_EQ(g[1].role, CadLayerRole::kUnused);
  EXPECT_NE(g[1].reason.find("möbel"), std::string::npos) << g[1].reason;
  EXPECT_EQ(g[2].role, CadLayerRole::kLabel);
  const CadLayerPatterns p = patterns_from_guesses(g, CadLayerPatterns{});
  EXPECT_EQ(p.walls, std::vector<std::string>{"0"});
  EXPECT_EQ(p.labels, std::vector<std::string>{"Info"});
  EXPECT_TRUE(patterns_find_walls(d, p));
  EXPECT_FALSE(patterns_find_walls(d, CadLayerPatterns{}));
}

}  // namespace
}  // namespace floorcue
