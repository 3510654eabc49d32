// Golden tests for the LiDAR obstacle rules (FC206, FC310) on the two-room map: the rooms
// are joined by a 1 m door gap (rows 40..59 of the wall in column 100; door id 1 covers
// columns 99..101). Storage is a LiDAR obstacle by default (the paper's code paints it).
#include <gtest/gtest.h>

#include "core/lint/lint_rule.hpp"
#include "tests/core/lint/lint_test_maps.hpp"

namespace floorcue::test {
namespace {

const OccupancyGrid& grid(const SemanticMap& map) { return map.levels[0].floor_plan.grid; }

SemanticMap with_storage(int c0, int r0, int c1, int r1) {
  SemanticMap map = two_rooms();
  map.levels[0].objects.push_back({4, "storage", cell_rect(grid(map), c0, r0, c1, r1)});
  return map;
}

TEST(LintRuleFC206, FlagsACabinetDrawnAcrossTheDoor) {
  const SemanticMap map = with_storage(95, 42, 105, 57);
  const LintReport report = lint(map);
  const auto doors = findings_of(report, rule::kObstacleClosesDoor);
  ASSERT_EQ(doors.size(), 1U);
  EXPECT_EQ(doors[0].object_id, 4);
  EXPECT_EQ(doors[0].where.pointer, "/levels/0/objects/3");
  EXPECT_NE(doors[0].message.find("lies across the gap of door 1"), std::string::npos) << doors[0].message;
  // Painted, it closes the only door: both rooms are cut off (FC310), each naming the cabinet.
  const auto rooms = findings_of(report, rule::kObstacleCutsOffRoom);
  ASSERT_EQ(rooms.size(), 2U);
  EXPECT_EQ(rooms[0].room_id, 1);
  EXPECT_EQ(rooms[1].room_id, 2);
  EXPECT_NE(rooms[0].message.find("is cut off from every other room once LiDAR obstacle object 4"),
            std::string::npos)
      << rooms[0].message;
  // Without the painting (FC307 looks at the floor plan alone) nothing is unreachable.
  EXPECT_TRUE(findings_of(report, rule::kRoomUnreachable).empty());
}

TEST(LintRuleFC206, FlagsACabinetThatLeavesTooNarrowAPassageToTheDoor) {
  // Columns 80..93, grown by 3 cells (0.15 m) to 77..96: 3 free columns (0.15 m) are left
  // between it and the wall, so the robot (0.5 m) cannot get to the gap; the door's own
  // rectangle (from column 99) is 0.1 m away, not covered.
  const SemanticMap map = with_storage(80, 30, 93, 69);
  const LintReport report = lint(map);
  const auto doors = findings_of(report, rule::kObstacleClosesDoor);
  ASSERT_EQ(doors.size(), 1U);
  EXPECT_NE(doors[0].message.find("leaves the robot (robot_width_m 0.50 m) no way through door 1"),
            std::string::npos)
      << doors[0].message;
  EXPECT_EQ(findings_of(report, rule::kObstacleCutsOffRoom).size(), 2U);
}

TEST(LintRuleFC206, ACabinetBesideTheDoorIsNoFinding) {
  // Against the wall just above the gap: its margin reaches into the gap's top row only.
  const SemanticMap map = with_storage(90, 62, 98, 80);
  EXPECT_TRUE(lint(map).findings.empty()) << lint(map).findings.size();
}

// FC206 and FC310 findings of a report.
size_t obstacle_findings(const LintReport& report) {
  return findings_of(report, rule::kObstacleClosesDoor).size() +
         findings_of(report, rule::kObstacleCutsOffRoom).size();
}

TEST(LintRuleFC206, OnlyLidarObstacleClassesCount) {
  SemanticMap map = with_storage(95, 42, 105, 57);
  map.find_class("storage")->lidar_obstacle = false;
  EXPECT_EQ(obstacle_findings(lint(map)), 0U);        // other rules still see a cabinet in two rooms
  map.levels[0].objects.back().class_name = "table";  // not an obstacle by default either
  EXPECT_EQ(obstacle_findings(lint(map)), 0U);
  map.find_class("table")->lidar_obstacle = true;
  EXPECT_EQ(findings_of(lint(map), rule::kObstacleClosesDoor).size(), 1U);
}

TEST(LintRuleFC310, TheMarginDecides) {
  // Columns 80..88: 11 free columns (0.55 m) to the wall in front of the gap, where the robot
  // (0.5 m) passes. Grown by the default 0.15 m only 8 are left: the left room's main part is
  // cut off, while the right room still reaches the strip of the left room at the door.
  const SemanticMap map = with_storage(80, 30, 88, 69);
  LintConfig config;
  config.lidar_obstacle_margin_m = 0.0;
  EXPECT_TRUE(lint(map, config).findings.empty());
  const LintReport report = lint(map);
  const auto rooms = findings_of(report, rule::kObstacleCutsOffRoom);
  ASSERT_EQ(rooms.size(), 1U);
  EXPECT_EQ(rooms[0].room_id, 1);
  EXPECT_TRUE(findings_of(report, rule::kObstacleClosesDoor).empty());  // the gap itself stays open
}

TEST(LintRuleFC310, FlagsARoomWhoseOnlyWayOutAnObstacleFills) {
  // A cabinet filling the right room's side of the gap (columns 101..110): the door's middle
  // (column 100) is 0.05 m from it, not covered, but the gap is closed.
  const SemanticMap map = with_storage(101, 38, 110, 61);
  const LintReport report = lint(map);
  EXPECT_EQ(findings_of(report, rule::kObstacleCutsOffRoom).size(), 2U);
  EXPECT_EQ(findings_of(report, rule::kObstacleClosesDoor).size(), 1U);
}

TEST(LintRuleFC310, RulesCanBeTurnedOff) {
  const SemanticMap map = with_storage(95, 42, 105, 57);
  LintConfig config;
  config.rule_levels["FC206"] = RuleLevel::kOff;
  config.rule_levels["FC310"] = RuleLevel::kOff;
  EXPECT_EQ(obstacle_findings(lint(map, config)), 0U);
  EXPECT_EQ(obstacle_findings(lint(map)), 3U);
}

}  // namespace
}  // namespace floorcue::test
