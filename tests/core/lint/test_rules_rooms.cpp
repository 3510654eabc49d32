// Golden tests for the room rules (FC301-FC309) on the two-room map.
#include <gtest/gtest.h>

#include "core/lint/lint_rule.hpp"
#include "tests/core/lint/lint_test_maps.hpp"

namespace floorcue::test {
namespace {

Room& left(SemanticMap& map) { return map.levels[0].rooms[0]; }
Room& right(SemanticMap& map) { return map.levels[0].rooms[1]; }
OccupancyGrid& grid(SemanticMap& map) { return map.levels[0].floor_plan.grid; }

TEST(LintRuleFC301, FlagsMissingTooFewAndCrossingRegions) {
  SemanticMap map = two_rooms();
  right(map).region.clear();
  EXPECT_NE(findings_of(lint(map), rule::kRoomInvalidRegion).at(0).message.find("has no region"),
            std::string::npos);
  right(map).region = {{6, 1}, {8, 1}};
  EXPECT_NE(findings_of(lint(map), rule::kRoomInvalidRegion).at(0).message.find("2 vertices"),
            std::string::npos);
  right(map).region = {{5.05, 0.05}, {9.95, 4.95}, {9.95, 0.05}, {5.05, 2.0}};  // a bow tie with area
  const auto found = findings_of(lint(map), rule::kRoomInvalidRegion);
  ASSERT_EQ(found.size(), 1U);
  EXPECT_NE(found[0].message.find("crosses itself"), std::string::npos);
  right(map).region = {{5.05, 0.05}, {9.95, 0.05}, {9.95, 4.95}, {5.05, 4.95}};
  EXPECT_TRUE(findings_of(lint(map), rule::kRoomInvalidRegion).empty());
}

TEST(LintRuleFC302, FlagsABlankNameOnly) {
  SemanticMap map = two_rooms();
  right(map).name = "  ";
  ASSERT_EQ(rules_of(lint(map)), std::vector<std::string>{"FC302"});
  EXPECT_EQ(lint(map).findings[0].room_id, 2);
  right(map).name = "R";
  EXPECT_TRUE(lint(map).findings.empty());
}

TEST(LintRuleFC303, FlagsAMissingCategory) {
  SemanticMap map = two_rooms();
  left(map).category.clear();
  ASSERT_EQ(rules_of(lint(map)), std::vector<std::string>{"FC303"});
  EXPECT_EQ(lint(map).findings[0].where.pointer, "/levels/0/rooms/0");
}

TEST(LintRuleFC304, FlagsARoomDrawnOverAWall) {
  SemanticMap map = two_rooms();
  right(map).region = cell_polygon(grid(map), 100, 0, 100, 39);  // the wall cells only
  EXPECT_EQ(findings_of(lint(map), rule::kRoomNoFreeSpace).size(), 1U);
  right(map).region = cell_polygon(grid(map), 100, 0, 101, 39);  // one free column: the robot may be there
  EXPECT_TRUE(findings_of(lint(map), rule::kRoomNoFreeSpace).empty());
}

TEST(LintRuleFC305, FlagsOverlapsAboveTheTolerance) {
  SemanticMap map = two_rooms();
  // The right room reaches 6 columns (0.3 m x 4.9 m = 1.47 m^2) into the left one.
  right(map).region = cell_polygon(grid(map), 94, 1, 198, 98);
  const auto found = findings_of(lint(map), rule::kRoomsOverlap);
  ASSERT_EQ(found.size(), 1U);
  EXPECT_NE(found[0].message.find("overlap by 1.47 m^2"), std::string::npos) << found[0].message;
  // One column (0.05 m x 4.9 m = 0.245 m^2) under a 0.3 m^2 tolerance passes.
  right(map).region = cell_polygon(grid(map), 99, 1, 198, 98);
  LintConfig config;
  config.room_overlap_tolerance_m2 = 0.3;
  EXPECT_TRUE(findings_of(lint(map, config), rule::kRoomsOverlap).empty());
}

TEST(LintRuleFC306, FlagsALargeFreeAreaOutsideEveryRoom) {
  SemanticMap map = two_rooms();
  // Columns 101..120 (1 m x 4.9 m) uncovered, joined by the 20-cell door gap: 1980 cells.
  right(map).region = cell_polygon(grid(map), 121, 1, 198, 98);
  const auto found = findings_of(lint(map), rule::kFreeSpaceOutsideRooms);
  ASSERT_EQ(found.size(), 1U);
  EXPECT_NE(found[0].message.find("4.95 m^2"), std::string::npos) << found[0].message;
  right(map).region = cell_polygon(grid(map), 102, 1, 198, 98);  // 118 cells = 0.295 m^2: ignored
  EXPECT_TRUE(findings_of(lint(map), rule::kFreeSpaceOutsideRooms).empty());
}

TEST(LintRuleFC307, FlagsARoomBehindADoorGapNarrowerThanTheRobot) {
  SemanticMap map = two_rooms();
  fill_cells(grid(map), 100, 40, 100, 48, 100);  // the 1 m gap shrinks to 11 cells (0.55 m)
  EXPECT_TRUE(findings_of(lint(map), rule::kRoomUnreachable).empty());
  fill_cells(grid(map), 100, 49, 100, 50, 100);  // 9 cells (0.45 m): too narrow for 0.5 m
  const auto found = findings_of(lint(map), rule::kRoomUnreachable);
  ASSERT_EQ(found.size(), 2U);  // each room is cut off from the other
  EXPECT_NE(found[0].message.find("no door gap wide enough"), std::string::npos);
  LintConfig config;
  config.robot_width_m = 0.3;
  EXPECT_TRUE(findings_of(lint(map, config), rule::kRoomUnreachable).empty());
}

TEST(LintRuleFC308, FlagsAnObjectFarFromEveryRoom) {
  SemanticMap map = two_rooms();
  right(map).region = cell_polygon(grid(map), 101, 1, 198, 60);  // the plant's corner is now outside
  const LintReport report = lint(map);
  const auto found = findings_of(report, rule::kObjectOutsideRooms);
  ASSERT_EQ(found.size(), 1U);
  EXPECT_EQ(found[0].object_id, 3);
  // Within room_margin_m (0.25 m) of a room it counts for that room.
  right(map).region = cell_polygon(grid(map), 101, 1, 198, 76);
  EXPECT_TRUE(findings_of(lint(map), rule::kObjectOutsideRooms).empty());
}

TEST(LintRuleFC309, FlagsATableAcrossTwoRoomsButNotADoor) {
  SemanticMap map = two_rooms();
  map.levels[0].find_object(2)->rect = cell_rect(grid(map), 80, 42, 120, 57);  // through the door gap
  const auto found = findings_of(lint(map), rule::kObjectInSeveralRooms);
  ASSERT_EQ(found.size(), 1U);
  EXPECT_EQ(found[0].object_id, 2);
  EXPECT_NE(found[0].message.find("room 1 (left), room 2 (right)"), std::string::npos) << found[0].message;
  map.levels[0].find_object(2)->class_name = "door";
  EXPECT_TRUE(findings_of(lint(map), rule::kObjectInSeveralRooms).empty());
}

TEST(LintRuleFC309, IgnoresASliverBelowTheMinimumShare) {
  SemanticMap map = two_rooms();
  // 40 of the table's 41 columns in the left room, one column (2.4 %) in the right one.
  map.levels[0].find_object(2)->rect = cell_rect(grid(map), 61, 42, 101, 57);
  EXPECT_TRUE(findings_of(lint(map), rule::kObjectInSeveralRooms).empty());
}

}  // namespace
}  // namespace floorcue::test
