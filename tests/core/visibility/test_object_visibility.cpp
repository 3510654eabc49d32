// The per-object API (editor: "what can the robot see from here"; lint: "never visible").

#include <algorithm>
#include <map>

#include <gtest/gtest.h>

#include "core/visibility/object_visibility.hpp"
#include "core/visibility/visibility_map.hpp"
#include "tests/core/visibility/synthetic_building.hpp"
#include "tests/core/visibility/visibility_test_util.hpp"

namespace floorcue::test {
namespace {

std::vector<int> ids_of(const std::vector<VisibleObject>& v) {
  std::vector<int> ids;
  for (const VisibleObject& o : v) ids.push_back(o.object_id);
  return ids;
}

TEST(ObjectVisibility, RoomAndDoorwayCellsSeeTheRightObjects) {
  SemanticMap map = text_map({
      "#########################",
      "#.........#.............#",
      "#.........#.............#",
      "#.........#.............#",
      "#.........#.............#",
      "#.........#.............#",
      "#########################",
  });
  const int desk = add_object(map, "desk", 2, 2, 3, 3);
  const int table = add_object(map, "table", 20, 2, 21, 3);
  const int chair = add_object(map, "chair", 6, 4, 6, 4);
  EXPECT_EQ(ids_of(objects_visible_from(map, 0, {}, 8, 3)), std::vector<int>{desk});
  EXPECT_EQ(ids_of(objects_visible_from(map, 0, {}, 8, 3, true)), (std::vector<int>{desk, chair}));
  map.levels[0].floor_plan.grid.set_value(10, 3, 0);  // open a door
  EXPECT_EQ(ids_of(objects_visible_from(map, 0, {}, 10, 3)), (std::vector<int>{desk, table}));
  EXPECT_TRUE(objects_visible_from(map, 0, {}, 0, 0).empty());   // a wall
  EXPECT_TRUE(objects_visible_from(map, 0, {}, -5, 2).empty());  // outside
  const auto from_desk = objects_visible_from(map, 0, {}, 2, 2);  // inside the desk: every bin
  ASSERT_FALSE(from_desk.empty());
  EXPECT_EQ(from_desk.front().bins.count(), 36);
}

// Per cell and class, the union of the bins of the objects equals the map's bins.
TEST(ObjectVisibility, AgreesWithTheClassMapEverywhere) {
  const SemanticMap map = synthetic_building({.width_px = 150, .height_px = 120, .objects = 30, .seed = 4});
  const VisibilityMap vis = VisibilityMap::build(map, 0, {});
  const OccupancyGrid& g = map.levels[0].floor_plan.grid;
  for (int row = 0; row < g.height_px(); row += 3) {
    for (int col = 0; col < g.width_px(); col += 3) {
      if (!g.is_free(col, row)) continue;
      std::map<int, BinMask> by_class;
      for (const VisibleObject& o : objects_visible_from(map, 0, {}, col, row)) {
        by_class[map.class_index(o.class_name)] |= o.bins;
      }
      for (int c = 0; c < vis.num_classes(); ++c) {
        const BinMask expected = by_class.count(c) != 0 ? by_class[c] : BinMask{};
        ASSERT_EQ(vis.visible_bins(col, row, c), expected) << col << "," << row << " class " << c;
      }
    }
  }
}

TEST(ObjectVisibility, ReachCountsMatchABruteForceOverAllCells) {
  const SemanticMap map = synthetic_building({.width_px = 90, .height_px = 80, .objects = 16, .seed = 13});
  const VisibilityConfig config{.bins = 12};
  const std::vector<ObjectReach> reach = object_reach(map, 0, config);
  const OccupancyGrid& g = map.levels[0].floor_plan.grid;
  std::map<int, ObjectReach> brute;
  for (int row = 0; row < g.height_px(); ++row) {
    for (int col = 0; col < g.width_px(); ++col) {
      for (const VisibleObject& o : objects_visible_from(map, 0, config, col, row, true)) {
        brute[o.object_id].cells += 1;
        brute[o.object_id].pairs += o.bins.count();
      }
    }
  }
  ASSERT_EQ(reach.size(), map.levels[0].objects.size());
  for (const ObjectReach& r : reach) {
    EXPECT_EQ(r.cells, brute[r.object_id].cells) << "object " << r.object_id;
    EXPECT_EQ(r.pairs, brute[r.object_id].pairs) << "object " << r.object_id;
  }
}

TEST(ObjectVisibility, NeverVisibleObjectsAreTheOnesNoCellReaches) {
  SemanticMap map = synthetic_building({.width_px = 200, .height_px = 160, .objects = 40, .seed = 6});
  const int outside = add_object(map, "sink", 400, 10, 410, 20);  // off the grid
  const std::vector<int> never = never_visible_objects(map, 0, {});
  std::vector<int> expected;
  for (const ObjectReach& r : object_reach(map, 0, {})) {
    if (r.cells == 0) expected.push_back(r.object_id);
  }
  EXPECT_EQ(never, expected);
  EXPECT_NE(std::find(never.begin(), never.end(), outside), never.end());
  EXPECT_NE(std::find(never.begin(), never.end(), 1), never.end());  // the one buried in the border
}

}  // namespace
}  // namespace floorcue::test
