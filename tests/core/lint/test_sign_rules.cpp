// FC701-FC705 on tests/core/lint's two-room map (lint_test_maps.hpp): a 10 x 5 m floor, a
// wall in column 100 (x 5.00-5.05 m) with a door gap at y 2-3 m.
#include <gtest/gtest.h>

#include <numbers>

#include "core/lint/lint_rule.hpp"
#include "tests/core/lint/lint_test_maps.hpp"

namespace floorcue::test {
namespace {

// A sign on the west face of the dividing wall, naming the left room, facing west.
Sign left_sign() { return {1, 1, "", {5.0, 1.0}, std::numbers::pi}; }
// A sign on the east face, naming the right room, facing east.
Sign right_sign() { return {2, 2, "", {5.05, 4.0}, 0.0}; }

TEST(LintSigns, WellPlacedSignsOfEveryRoomAreClean) {
  SemanticMap map = two_rooms();
  map.levels[0].signs = {left_sign(), right_sign()};
  EXPECT_EQ(rules_of(lint(map)), std::vector<std::string>{});
}

TEST(LintSigns, ANamedRoomWithoutASignIsAFindingOnlyWhereTheLevelHasSigns) {
  SemanticMap map = two_rooms();
  EXPECT_TRUE(findings_of(lint(map), rule::kRoomWithoutSign).empty());  // no signs at all
  map.levels[0].signs = {left_sign()};
  const auto found = findings_of(lint(map), rule::kRoomWithoutSign);
  ASSERT_EQ(found.size(), 1U);
  EXPECT_EQ(found[0].room_id, 2);
}

TEST(LintSigns, ASignInOpenFloorOrFacingItsWallIsNotOnAWall) {
  SemanticMap map = two_rooms();
  map.levels[0].signs = {left_sign(), right_sign(), {3, 1, "Lobby", {2.5, 1.0}, 0.0}, {4, 2, "", {5.0, 4.0}, 0.0}};
  const auto found = findings_of(lint(map), rule::kSignNotOnWall);
  ASSERT_EQ(found.size(), 2U);
  EXPECT_NE(found[0].message.find("sign 3 (\"Lobby\") has no wall behind it"), std::string::npos) << found[0].message;
  EXPECT_EQ(found[0].where.pointer, "/levels/0/signs/2");
  EXPECT_NE(found[1].message.find("sign 4"), std::string::npos) << found[1].message;
}

TEST(LintSigns, ASignInASlotTooNarrowToReadFromIsUnreadable) {
  SemanticMap map = two_rooms();
  OccupancyGrid& grid = map.levels[0].floor_plan.grid;
  // A slot one cell wide and deep in front of the sign: walls in column 98 and caps in column
  // 99 above and below row 80 (y 0.95-1.0 m).
  fill_cells(grid, 98, 77, 98, 83, 100);
  fill_cells(grid, 99, 77, 99, 79, 100);
  fill_cells(grid, 99, 81, 99, 83, 100);
  map.levels[0].signs = {{1, 1, "", {5.0, 0.975}, std::numbers::pi}, right_sign()};
  const auto found = findings_of(lint(map), rule::kSignUnreadable);
  ASSERT_EQ(found.size(), 1U) << ::testing::PrintToString(rules_of(lint(map)));
  EXPECT_NE(found[0].message.find("can be read from no free cell"), std::string::npos);
}

TEST(LintSigns, SignsOfTwoRoomsThatReadAlikeAreAFinding) {
  SemanticMap map = two_rooms();
  Sign a = left_sign();
  Sign b = right_sign();
  a.text = "Lab 1";
  b.text = "LAB-l";  // the same to text recognition
  map.levels[0].signs = {a, b};
  const auto found = findings_of(lint(map), rule::kSignSameText);
  ASSERT_EQ(found.size(), 1U);
  EXPECT_NE(found[0].message.find("read alike to text recognition"), std::string::npos) << found[0].message;
  // Two signs of one room (two doors) are fine.
  b.room_id = 1;
  b.position = {5.0, 4.0};
  b.facing_rad = std::numbers::pi;
  map.levels[0].signs = {a, b};
  EXPECT_TRUE(findings_of(lint(map), rule::kSignSameText).empty());
}

TEST(LintSigns, ASignWithoutTextOrNamedRoomIsAnError) {
  SemanticMap map = two_rooms();
  Sign orphan = left_sign();
  orphan.room_id = 9;
  map.levels[0].signs = {orphan, right_sign()};
  const auto found = findings_of(lint(map), rule::kSignWithoutText);
  ASSERT_EQ(found.size(), 1U);
  EXPECT_NE(found[0].message.find("names room 9, which does not exist"), std::string::npos) << found[0].message;
  EXPECT_EQ(found[0].severity, Severity::kError);
}

}  // namespace
}  // namespace floorcue::test
