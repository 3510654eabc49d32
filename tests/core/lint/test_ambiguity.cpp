// The ambiguity rule (FC601): golden maps of look-alike rooms, and the congruence and
// layout tests it is built from.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "core/lint/ambiguity.hpp"
#include "core/lint/lint_rule.hpp"
#include "core/lint/room_cover.hpp"
#include "tests/core/lint/lint_test_maps.hpp"

namespace floorcue::test {
namespace {

// n rooms of 99 x 98 cells (4.95 m x 4.9 m) in a row above a corridor (rows 100..138); room k
// (id k + 1, "R<k+1>") has a 1 m door gap in its bottom wall starting `door_offsets[k]`
// cells from its left wall, and a door object in it (id 100 + k). The corridor is room 100.
SemanticMap row_of_rooms(const std::vector<int>& door_offsets) {
  const int n = static_cast<int>(door_offsets.size());
  SemanticMap map;
  map.classes = default_classes();
  map.categories = default_categories();
  Level level;
  level.id = "0";
  OccupancyGrid g(n * 100 + 1, 140, kRes, Point2::Zero(), 0);
  fill_cells(g, 0, 0, g.width_px() - 1, 0, 100);
  fill_cells(g, 0, 139, g.width_px() - 1, 139, 100);
  fill_cells(g, 0, 0, 0, 139, 100);
  fill_cells(g, g.width_px() - 1, 0, g.width_px() - 1, 139, 100);
  fill_cells(g, 0, 99, g.width_px() - 1, 99, 100);
  for (int k = 0; k < n; ++k) {
    const int c = k * 100;
    fill_cells(g, c, 0, c, 99, 100);
    const int d = c + door_offsets[static_cast<size_t>(k)];
    fill_cells(g, d, 99, d + 19, 99, 0);
    level.rooms.push_back(
        {k + 1, "R" + std::to_string(k + 1), "office", cell_polygon(g, c + 1, 1, c + 99, 98)});
    level.objects.push_back({100 + k, "door", cell_rect(g, d, 98, d + 19, 100)});
  }
  level.rooms.push_back({100, "corridor", "corridor", cell_polygon(g, 1, 100, g.width_px() - 2, 138)});
  level.floor_plan.grid = std::move(g);
  map.levels.push_back(std::move(level));
  return map;
}

void add_object(SemanticMap& map, int id, const std::string& cls, int room_k, int c0, int r0, int c1,
                int r1) {
  const OccupancyGrid& g = map.levels[0].floor_plan.grid;
  const int c = room_k * 100;
  map.levels[0].objects.push_back({id, cls, cell_rect(g, c + c0, r0, c + c1, r1)});
}

std::vector<int> group_room_ids(const Diagnostic& d, const SemanticMap& map) {
  std::vector<int> ids;
  for (const Room& r : map.levels[0].rooms) {
    if (d.message.find("room " + std::to_string(r.id) + " (") != std::string::npos) ids.push_back(r.id);
  }
  return ids;
}

TEST(LintRuleFC601, NamesIdenticalRoomsAndSuggestsATieBreaker) {
  SemanticMap map = row_of_rooms({10, 10, 10});
  for (int k = 0; k < 3; ++k) add_object(map, 200 + k, "table", k, 20, 20, 60, 40);
  const LintReport report = lint(map);
  ASSERT_EQ(rules_of(report), std::vector<std::string>{"FC601"});
  const Diagnostic& d = report.findings[0];
  EXPECT_EQ(d.severity, Severity::kWarning);
  EXPECT_EQ(d.room_id, 1);
  EXPECT_EQ(group_room_ids(d, map), (std::vector<int>{1, 2, 3}));
  EXPECT_NE(d.message.find("room 1 (R1), room 2 (R2) and room 3 (R3) look the same"), std::string::npos)
      << d.message;
  EXPECT_NE(d.message.find("1 door, 1 table"), std::string::npos) << d.message;
  EXPECT_NE(d.message.find("to all but one of them"), std::string::npos) << d.message;
  EXPECT_NE(d.message.find("a class none of them has (desk, drawers, extinguisher)"), std::string::npos)
      << d.message;
}

TEST(LintRuleFC601, ADistinctObjectInOneRoomLeavesTheOthersAmbiguous) {
  SemanticMap map = row_of_rooms({10, 10, 10});
  add_object(map, 300, "plant", 1, 80, 10, 90, 20);
  const auto found = findings_of(lint(map), rule::kAmbiguousRooms);
  ASSERT_EQ(found.size(), 1U);
  EXPECT_EQ(group_room_ids(found[0], map), (std::vector<int>{1, 3}));
  EXPECT_NE(found[0].message.find("to one of them"), std::string::npos);
}

TEST(LintRuleFC601, DistinctLayoutsOfTheSameClassesAreNotAmbiguous) {
  // Same classes in each room; a table 2 m away from where the other rooms have theirs.
  SemanticMap map = row_of_rooms({10, 10});
  add_object(map, 200, "table", 0, 20, 20, 40, 40);
  add_object(map, 201, "table", 1, 60, 20, 80, 40);
  EXPECT_TRUE(findings_of(lint(map), rule::kAmbiguousRooms).empty());
}

TEST(LintRuleFC601, RectanglesOffByLessThanTheToleranceStillMatch) {
  SemanticMap map = row_of_rooms({10, 10});
  add_object(map, 200, "table", 0, 20, 20, 40, 40);
  add_object(map, 201, "table", 1, 36, 20, 56, 40);  // 0.8 m further right: within 1.25 m
  EXPECT_EQ(findings_of(lint(map), rule::kAmbiguousRooms).size(), 1U);
  LintConfig strict;
  strict.ambiguity.semantic_tolerance_m = 0.5;
  EXPECT_TRUE(findings_of(lint(map, strict), rule::kAmbiguousRooms).empty());
}

TEST(LintRuleFC601, ADoorGapElsewhereMakesRoomsDifferent) {
  SemanticMap map = row_of_rooms({10, 40});  // 1.5 m apart along the wall
  EXPECT_TRUE(findings_of(lint(map), rule::kAmbiguousRooms).empty());
}

TEST(LintRuleFC601, MirrorImagesCountUnlessDisabled) {
  // Door gaps at 10 and 70 cells from the left wall: mirror images in a 99-cell room.
  SemanticMap map = row_of_rooms({10, 70});
  EXPECT_EQ(findings_of(lint(map), rule::kAmbiguousRooms).size(), 1U);
  LintConfig rigid;
  rigid.ambiguity.allow_mirror = false;
  EXPECT_TRUE(findings_of(lint(map, rigid), rule::kAmbiguousRooms).empty());
}

TEST(LintRuleFC601, DynamicObjectsDoNotDistinguishRooms) {
  SemanticMap map = row_of_rooms({10, 10});
  add_object(map, 200, "chair", 0, 20, 20, 30, 30);  // moves: not a cue (Sec. III-E)
  EXPECT_EQ(findings_of(lint(map), rule::kAmbiguousRooms).size(), 1U);
}

// Shapes for the congruence unit tests: an L-shaped room drawn at two places of one grid.
struct TwoShapes {
  OccupancyGrid grid{200, 200, kRes, Point2::Zero(), 100};
  std::vector<std::vector<CellSpan>> spans;
};

// Carves an L with no symmetry of its own (a 60 x 20 bar and a 20 x 30 leg) in one of 8
// orientations at (c, r); the room region is a 77 x 77 cell square around it.
void carve_l(TwoShapes& s, int c, int r, int orientation) {
  std::vector<std::array<int, 4>> parts = {{0, 0, 59, 19}, {0, 20, 19, 49}};  // c0 r0 c1 r1 in a 60x60 box
  for (auto p : parts) {
    for (int k = 0; k < (orientation & 3); ++k) p = {59 - p[3], p[0], 59 - p[1], p[2]};  // rotate 90
    if ((orientation & 4) != 0) p = {59 - p[2], p[1], 59 - p[0], p[3]};                  // mirror
    fill_cells(s.grid, c + p[0], r + p[1], c + p[2], r + p[3], 0);
  }
  s.spans.push_back(polygon_spans(cell_polygon(s.grid, c - 1, r - 1, c + 75, r + 75), s.grid));
}

std::vector<RoomShape> shapes_of(TwoShapes& s) {
  cv::Mat free(s.grid.height_px(), s.grid.width_px(), CV_8U);
  for (int r = 0; r < free.rows; ++r)
    for (int c = 0; c < free.cols; ++c) free.at<uint8_t>(r, c) = s.grid.is_free(c, r) ? 1 : 0;
  std::vector<RoomShape> out;
  for (size_t i = 0; i < s.spans.size(); ++i)
    out.push_back(make_room_shape(static_cast<int>(i), s.spans[i], free, s.grid, 0.2));
  return out;
}

TEST(RoomCongruence, FindsAnLShapeRotatedByEachQuarterTurn) {
  for (int orientation = 0; orientation < 4; ++orientation) {
    TwoShapes s;
    carve_l(s, 10, 10, 0);
    carve_l(s, 110, 110, orientation);
    const auto shapes = shapes_of(s);
    const auto ts = congruences(shapes[0], shapes[1], AmbiguityConfig{});
    ASSERT_EQ(ts.size(), 1U) << orientation;  // an L has no symmetry of its own
    const Orthogonal2 expected = Eigen::Rotation2Dd(-orientation * std::numbers::pi / 2).toRotationMatrix();
    EXPECT_LT((ts[0] - expected).norm(), 1e-9) << orientation << "\n" << ts[0];
  }
}

TEST(RoomCongruence, MirroredLMatchesOnlyWhenMirroringIsAllowed) {
  TwoShapes s;
  carve_l(s, 10, 10, 0);
  carve_l(s, 110, 110, 4);
  const auto shapes = shapes_of(s);
  EXPECT_EQ(congruences(shapes[0], shapes[1], AmbiguityConfig{}).size(), 1U);
  AmbiguityConfig rigid;
  rigid.allow_mirror = false;
  EXPECT_TRUE(congruences(shapes[0], shapes[1], rigid).empty());
}

TEST(RoomCongruence, APillarOrALongerArmBreaksCongruence) {
  TwoShapes s;
  carve_l(s, 10, 10, 0);
  carve_l(s, 110, 110, 0);
  fill_cells(s.grid, 120, 120, 125, 125, 100);  // a 0.3 m pillar in the second L's corner
  auto shapes = shapes_of(s);
  EXPECT_TRUE(congruences(shapes[0], shapes[1], AmbiguityConfig{}).empty());
  TwoShapes t;
  carve_l(t, 10, 10, 0);
  carve_l(t, 110, 110, 0);
  fill_cells(t.grid, 170, 110, 179, 129, 0);  // the bar 0.5 m longer
  shapes = shapes_of(t);
  EXPECT_TRUE(congruences(shapes[0], shapes[1], AmbiguityConfig{}).empty());
}

TEST(RoomCongruence, ARectangleHasFourSymmetriesAndASquareEight) {
  TwoShapes s;
  fill_cells(s.grid, 10, 10, 69, 39, 0);
  s.spans.push_back(polygon_spans(cell_polygon(s.grid, 9, 9, 70, 40), s.grid));
  fill_cells(s.grid, 110, 110, 149, 149, 0);
  s.spans.push_back(polygon_spans(cell_polygon(s.grid, 109, 109, 150, 150), s.grid));
  const auto shapes = shapes_of(s);
  EXPECT_EQ(congruences(shapes[0], shapes[0], AmbiguityConfig{}).size(), 4U);
  EXPECT_EQ(congruences(shapes[1], shapes[1], AmbiguityConfig{}).size(), 8U);
  EXPECT_TRUE(congruences(shapes[0], shapes[1], AmbiguityConfig{}).empty());
}

std::array<Point2, 4> box(double x0, double y0, double x1, double y1) {
  return {Point2(x0, y0), Point2(x1, y0), Point2(x1, y1), Point2(x0, y1)};
}

TEST(RectangleHausdorff, IsTheLargestVertexDistance) {
  EXPECT_DOUBLE_EQ(hausdorff_distance(box(0, 0, 1, 1), box(0, 0, 1, 1)), 0.0);
  EXPECT_DOUBLE_EQ(hausdorff_distance(box(0, 0, 1, 1), box(1, 0, 2, 1)), 1.0);
  EXPECT_DOUBLE_EQ(hausdorff_distance(box(0, 0, 2, 2), box(0, 0, 1, 1)), std::sqrt(2.0));  // containment
}

TEST(LayoutMatch, NeedsEqualClassMultisetsAndAOneToOnePairing) {
  const Orthogonal2 id = Orthogonal2::Identity();
  const std::vector<PlacedObject> a = {{1, "table", box(0, 0, 1, 1)}, {2, "table", box(3, 0, 4, 1)}};
  std::vector<PlacedObject> b = {{3, "table", box(3.5, 0, 4.5, 1)}, {4, "table", box(0.5, 0, 1.5, 1)}};
  EXPECT_TRUE(layouts_match(a, b, id, 1.25));
  // Both of b's tables near a's first one: no one-to-one pairing.
  b = {{3, "table", box(0.5, 0, 1.5, 1)}, {4, "table", box(0, 0.5, 1, 1.5)}};
  EXPECT_FALSE(layouts_match(a, b, id, 1.25));
  b = {{3, "table", box(0, 0, 1, 1)}, {4, "desk", box(3, 0, 4, 1)}};
  EXPECT_FALSE(layouts_match(a, b, id, 1.25));
  // A half turn maps (0.5, 0.5) to (-0.5, -0.5).
  const Orthogonal2 half = -Orthogonal2::Identity();
  EXPECT_TRUE(layouts_match({{1, "sink", box(0, 0, 1, 1)}}, {{2, "sink", box(-1, -1, 0, 0)}}, half, 0.01));
}

}  // namespace
}  // namespace floorcue::test
