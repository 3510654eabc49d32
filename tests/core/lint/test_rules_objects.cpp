// Golden tests for the object rectangle rules (FC201-FC205) on the two-room map.
#include <gtest/gtest.h>

#include <limits>

#include "core/lint/lint_rule.hpp"
#include "tests/core/lint/lint_test_maps.hpp"

namespace floorcue::test {
namespace {

Object& table(SemanticMap& map) { return *map.levels[0].find_object(2); }

TEST(LintRuleFC201, FlagsAnInvertedRectangleAndNamesTheFix) {
  SemanticMap map = two_rooms();
  Rect& r = table(map).rect;
  std::swap(r.x_min_m, r.x_max_m);
  const LintReport report = lint(map);
  ASSERT_EQ(rules_of(report), std::vector<std::string>{"FC201"});
  EXPECT_EQ(report.findings[0].object_id, 2);
  EXPECT_NE(report.findings[0].message.find("expected [1.000, 2.950, 2.550, 4.000]"), std::string::npos)
      << report.findings[0].message;
}

TEST(LintRuleFC202, FlagsAZeroWidthRectangleButNotAThinOne) {
  SemanticMap map = two_rooms();
  table(map).rect.x_max_m = table(map).rect.x_min_m;
  EXPECT_EQ(rules_of(lint(map)), std::vector<std::string>{"FC202"});
  table(map).rect.x_max_m = table(map).rect.x_min_m + 0.02;  // thinner than a cell: still an object
  EXPECT_TRUE(lint(map).findings.empty());
}

TEST(LintRuleFC202, FlagsANonFiniteCoordinate) {
  SemanticMap map = two_rooms();
  table(map).rect.y_max_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(rules_of(lint(map)), std::vector<std::string>{"FC202"});
}

TEST(LintRuleFC203, FlagsARectanglePastTheFloorPlanEdge) {
  SemanticMap map = two_rooms();
  // The plan spans x in [0, 10]; the plant reaches 0.3 m past its right edge.
  map.levels[0].find_object(3)->rect = {9.5, 4.0, 10.3, 4.5};
  const auto found = findings_of(lint(map), rule::kObjectOutsideFloorPlan);
  ASSERT_EQ(found.size(), 1U);
  EXPECT_NE(found[0].message.find("extends 0.30 m past"), std::string::npos) << found[0].message;
  map.levels[0].find_object(3)->rect = {9.5, 4.0, 10.0, 4.5};  // touching the edge is inside
  EXPECT_TRUE(findings_of(lint(map), rule::kObjectOutsideFloorPlan).empty());
}

TEST(LintRuleFC203, SaysWhenARectangleIsEntirelyOff) {
  SemanticMap map = two_rooms();
  map.levels[0].find_object(3)->rect = {20, 20, 21, 21};
  const auto found = findings_of(lint(map), rule::kObjectOutsideFloorPlan);
  ASSERT_EQ(found.size(), 1U);
  EXPECT_NE(found[0].message.find("entirely outside"), std::string::npos);
  EXPECT_EQ(lint(map).findings.size(), 1U);  // nothing else is judged for an object off the plan
}

TEST(LintRuleFC204, FlagsAnObjectBuriedInAThickWall) {
  SemanticMap map = two_rooms();
  OccupancyGrid& g = map.levels[0].floor_plan.grid;
  fill_cells(g, 150, 10, 170, 30, 100);              // a solid block in the right room
  table(map).rect = cell_rect(g, 155, 15, 165, 25);  // inside it, 4 cells from free space
  const LintReport report = lint(map);
  EXPECT_EQ(findings_of(report, rule::kObjectInSolid).size(), 1U);
  table(map).rect = cell_rect(g, 155, 15, 170, 25);  // reaches the block's edge: free cells next to it
  EXPECT_TRUE(findings_of(lint(map), rule::kObjectInSolid).empty());
}

TEST(LintRuleFC204, CountsUnknownCellsAsSolid) {
  SemanticMap map = two_rooms();
  OccupancyGrid& g = map.levels[0].floor_plan.grid;
  fill_cells(g, 150, 10, 170, 30, -1);
  table(map).rect = cell_rect(g, 155, 15, 165, 25);
  EXPECT_EQ(findings_of(lint(map), rule::kObjectInSolid).size(), 1U);
}

TEST(LintRuleFC205, FlagsAnObjectInAClosetTooSmallForTheRobot) {
  SemanticMap map = two_rooms();
  OccupancyGrid& g = map.levels[0].floor_plan.grid;
  // A sealed 0.45 m x 0.45 m closet inside a solid block of the right room: the object has
  // free cells around it (not FC204), but the robot (0.5 m) fits nowhere in the closet and
  // no ray leaves it.
  fill_cells(g, 150, 10, 170, 30, 100);
  fill_cells(g, 156, 16, 164, 24, 0);
  table(map).rect = cell_rect(g, 157, 17, 163, 23);
  const LintReport bad = lint(map);
  EXPECT_TRUE(findings_of(bad, rule::kObjectInSolid).empty());
  ASSERT_EQ(findings_of(bad, rule::kObjectNeverVisible).size(), 1U);
  EXPECT_EQ(findings_of(bad, rule::kObjectNeverVisible)[0].object_id, 2);
  // The same closet open to the room through its west wall: seen from the room.
  fill_cells(g, 150, 16, 155, 24, 0);
  EXPECT_TRUE(findings_of(lint(map), rule::kObjectNeverVisible).empty());
}

TEST(LintRuleFC205, MaxRangeMakesFarObjectsInvisible) {
  SemanticMap map = two_rooms();
  OccupancyGrid& g = map.levels[0].floor_plan.grid;
  // A plant at the end of a 3 m long, 0.3 m wide dead-end corridor the robot cannot enter.
  fill_cells(g, 130, 10, 198, 30, 100);
  fill_cells(g, 130, 17, 197, 22, 0);
  map.levels[0].find_object(3)->rect = cell_rect(g, 192, 18, 197, 21);
  EXPECT_TRUE(findings_of(lint(map), rule::kObjectNeverVisible).empty());
  LintConfig config;
  config.visibility_max_range_m = 1.0;
  EXPECT_EQ(findings_of(lint(map, config), rule::kObjectNeverVisible).size(), 1U);
}

}  // namespace
}  // namespace floorcue::test
