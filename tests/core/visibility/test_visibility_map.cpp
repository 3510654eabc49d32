// Hand-checked cells of the visibility model and the query contract.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/visibility/visibility_map.hpp"
#include "tests/core/visibility/synthetic_building.hpp"
#include "tests/core/visibility/visibility_test_util.hpp"

namespace floorcue::test {
namespace {

// Two rooms side by side; `door` opens rows 3-4 of the wall between them (column 10).
SemanticMap two_rooms(bool door) {
  SemanticMap map = text_map({
      "#########################",
      "#.........#.............#",
      "#.........#.............#",
      std::string("#.........") + (door ? "." : "#") + ".............#",
      std::string("#.........") + (door ? "." : "#") + ".............#",
      "#.........#.............#",
      "#########################",
  });
  add_object(map, "desk", 2, 2, 3, 3);
  add_object(map, "table", 20, 2, 21, 3);
  add_object(map, "sink", 14, 1, 15, 1);
  return map;
}

int cls(const SemanticMap& map, const std::string& name) { return map.class_index(name); }

// The query as a double (gtest's NEAR takes doubles).
double cosine(const VisibilityMap& vis, int col, int row, int class_index, double bearing_rad) {
  return static_cast<double>(vis.best_cosine(col, row, class_index, bearing_rad));
}
double mask_cosine(const BinMask& mask, int bins, double position) {
  return static_cast<double>(best_cosine_in_mask(mask, bins, position));
}

TEST(VisibilityMap, PointInClosedRoomSeesNoObjectOutsideIt) {
  const SemanticMap map = two_rooms(false);
  const VisibilityMap vis = VisibilityMap::build(map, 0, {});
  for (int row = 1; row <= 5; ++row) {
    for (int col = 1; col <= 9; ++col) {
      EXPECT_FALSE(vis.any_visible(col, row, cls(map, "table"))) << col << "," << row;
      EXPECT_FALSE(vis.any_visible(col, row, cls(map, "sink"))) << col << "," << row;
      EXPECT_EQ(vis.best_cosine(col, row, cls(map, "table"), 0.0), VisibilityMap::kNotVisible);
    }
  }
  EXPECT_TRUE(vis.any_visible(6, 3, cls(map, "desk")));
  EXPECT_TRUE(vis.any_visible(18, 3, cls(map, "table")));
  EXPECT_FALSE(vis.any_visible(18, 3, cls(map, "desk")));
}

TEST(VisibilityMap, PointInDoorwaySeesBothSides) {
  const SemanticMap map = two_rooms(true);
  const VisibilityMap vis = VisibilityMap::build(map, 0, {});
  EXPECT_TRUE(vis.any_visible(10, 3, cls(map, "desk")));
  EXPECT_TRUE(vis.any_visible(10, 3, cls(map, "table")));
  EXPECT_TRUE(vis.any_visible(10, 4, cls(map, "desk")));
  EXPECT_TRUE(vis.any_visible(10, 4, cls(map, "table")));
  // Through the door, part of room A now sees the table, but not its corners behind the wall.
  EXPECT_TRUE(vis.any_visible(8, 4, cls(map, "table")));
  EXPECT_FALSE(vis.any_visible(1, 1, cls(map, "table")));
}

// A corridor 31 cells long with one object straight east of cell (5, 2).
SemanticMap corridor_with(const std::string& cls_name, int c0, int r0, int c1, int r1) {
  SemanticMap map = text_map({
      "#################################",
      "#...............................#",
      "#...............................#",
      "#...............................#",
      "#################################",
  });
  add_object(map, cls_name, c0, r0, c1, r1);
  return map;
}

TEST(VisibilityMap, BinsPointAtWorldAngles) {
  // 10 cells east, one cell tall: seen in bin 0 only (half-width atan(0.5 / 10) < 5 degrees).
  SemanticMap map = corridor_with("sink", 15, 2, 15, 2);
  const VisibilityMap vis = VisibilityMap::build(map, 0, {});
  const BinMask bins = vis.visible_bins(5, 2, cls(map, "sink"));
  EXPECT_EQ(bins, (BinMask{1, 0}));
  // World +y is up: from below (row 3) the object is north-east-ish, from above south-east.
  map.levels[0].objects[0].rect = cells_rect(map, 5, 1, 5, 1);  // now straight north of (5, 3)
  const VisibilityMap north = VisibilityMap::build(map, 0, {});
  EXPECT_TRUE(north.visible_bins(5, 3, cls(map, "sink")).test(9));  // 90 degrees
  EXPECT_FALSE(north.visible_bins(5, 3, cls(map, "sink")).test(27));
}

TEST(VisibilityMap, BestCosineIsCosineToNearestVisibleBin) {
  const SemanticMap map = corridor_with("sink", 15, 2, 15, 2);
  const VisibilityMap vis = VisibilityMap::build(map, 0, {});
  const int sink = cls(map, "sink");
  EXPECT_NEAR(cosine(vis, 5, 2, sink, 0.0), 1.0, 1e-6);
  EXPECT_NEAR(cosine(vis, 5, 2, sink, 0.1), std::cos(0.1), 1e-6);
  EXPECT_NEAR(cosine(vis, 5, 2, sink, -0.1), std::cos(0.1), 1e-6);
  EXPECT_NEAR(cosine(vis, 5, 2, sink, 2 * std::numbers::pi + 0.3), std::cos(0.3), 1e-6);
  EXPECT_NEAR(cosine(vis, 5, 2, sink, std::numbers::pi / 2), 0.0, 1e-6);
  EXPECT_NEAR(cosine(vis, 5, 2, sink, std::numbers::pi), -1.0, 1e-6);
  EXPECT_NEAR(cosine(vis, 5, 2, sink, -7 * std::numbers::pi), -1.0, 1e-6);
}

TEST(BinMask, BestCosineWrapsAroundTheCircle) {
  const double deg = std::numbers::pi / 180;
  BinMask m;
  m.set(0);
  m.set(18);
  EXPECT_NEAR(mask_cosine(m, 36, 9.0), 0.0, 1e-6);           // 90 degrees from both
  EXPECT_NEAR(mask_cosine(m, 36, 35.5), std::cos(5 * deg), 1e-6);  // across 0
  BinMask high;
  high.set(100);
  EXPECT_NEAR(mask_cosine(high, 128, 100.25), std::cos(0.25 * 2 * std::numbers::pi / 128), 1e-6);
  EXPECT_NEAR(mask_cosine(high, 128, 36.0), -1.0, 1e-6);
  const NearestBins n = nearest_set_bins(high, 128, 3);
  EXPECT_EQ(n.below, 31);  // 3 -> 0 -> 127 -> 100
  EXPECT_EQ(n.above, 97);
}

TEST(VisibilityMap, NotVisibleOutsideGridOnWallsForDynamicAndBadInput) {
  const SemanticMap map = corridor_with("sink", 15, 2, 15, 2);
  const VisibilityMap vis = VisibilityMap::build(map, 0, {});
  const int sink = cls(map, "sink");
  EXPECT_EQ(vis.best_cosine(-1, 2, sink, 0.0), VisibilityMap::kNotVisible);
  EXPECT_EQ(vis.best_cosine(vis.width_px(), 2, sink, 0.0), VisibilityMap::kNotVisible);
  EXPECT_EQ(vis.best_cosine(5, vis.height_px(), sink, 0.0), VisibilityMap::kNotVisible);
  EXPECT_EQ(vis.best_cosine(5, 0, sink, 0.0), VisibilityMap::kNotVisible);  // a wall cell
  EXPECT_EQ(vis.best_cosine(5, 2, -1, 0.0), VisibilityMap::kNotVisible);
  EXPECT_EQ(vis.best_cosine(5, 2, vis.num_classes(), 0.0), VisibilityMap::kNotVisible);
  EXPECT_EQ(vis.best_cosine(5, 2, sink, std::nan("")), VisibilityMap::kNotVisible);
  EXPECT_EQ(vis.best_cosine(5, 2, sink, INFINITY), VisibilityMap::kNotVisible);
  EXPECT_FALSE(vis.any_visible(5, 0, sink));
  EXPECT_EQ(vis.num_classes(), static_cast<int>(map.classes.size()));
}

TEST(VisibilityMap, DynamicClassesAreNotModelledAndDoNotBlock) {
  SemanticMap map = corridor_with("chair", 10, 2, 10, 2);  // chair is dynamic (paper Table I)
  add_object(map, "sink", 15, 1, 15, 3);
  const VisibilityMap vis = VisibilityMap::build(map, 0, {});
  EXPECT_FALSE(vis.modelled(cls(map, "chair")));
  EXPECT_TRUE(vis.modelled(cls(map, "sink")));
  EXPECT_FALSE(vis.any_visible(5, 2, cls(map, "chair")));
  EXPECT_TRUE(vis.visible_bins(5, 2, cls(map, "sink")).test(0));  // seen through the chair
  EXPECT_EQ(vis.footprints().size(), 1U);
}

TEST(VisibilityMap, MaxRangeLimitsWhatRaysReach) {
  const SemanticMap map = corridor_with("sink", 15, 2, 15, 2);  // enters at 9.5 cells = 0.95 m
  EXPECT_TRUE(VisibilityMap::build(map, 0, {}).any_visible(5, 2, cls(map, "sink")));
  EXPECT_TRUE(VisibilityMap::build(map, 0, {.max_range_m = 0.96}).any_visible(5, 2, cls(map, "sink")));
  EXPECT_FALSE(VisibilityMap::build(map, 0, {.max_range_m = 0.94}).any_visible(5, 2, cls(map, "sink")));
}

TEST(VisibilityMap, ObjectOnAWallIsSeen) {
  const SemanticMap map = corridor_with("whiteboard", 12, 0, 16, 0);  // drawn over the top wall
  const VisibilityMap vis = VisibilityMap::build(map, 0, {});
  EXPECT_TRUE(vis.visible_bins(14, 3, cls(map, "whiteboard")).test(9));
}

TEST(VisibilityMap, RaysDoNotSlipBetweenCellsTouchingAtACorner) {
  // A one-pixel diagonal wall; the 45-degree ray from (4, 7) meets it only at cell corners.
  SemanticMap map = text_map({
      "############",
      "#..........#",
      "#..........#",
      "#...#......#",
      "#....#.....#",
      "#.....#....#",
      "#......#...#",
      "#..........#",
      "############",
  });
  add_object(map, "plant", 8, 2, 9, 3);
  const VisibilityMap vis = VisibilityMap::build(map, 0, {.bins = 8});
  EXPECT_FALSE(vis.visible_bins(3, 7, cls(map, "plant")).test(1)) << "leaked through the diagonal wall";
  EXPECT_TRUE(vis.visible_bins(9, 7, cls(map, "plant")).test(2));  // straight up, no wall in between
}

TEST(VisibilityMap, BinsAbove64UseTheHighWord) {
  const SemanticMap map = corridor_with("sink", 5, 3, 5, 3);  // south of (5, 1)
  const VisibilityMap vis = VisibilityMap::build(map, 0, {.bins = 100});
  EXPECT_TRUE(vis.visible_bins(5, 1, cls(map, "sink")).test(75));  // 270 degrees
  EXPECT_NEAR(cosine(vis, 5, 1, cls(map, "sink"), 1.5 * std::numbers::pi), 1.0, 1e-6);
}

TEST(VisibilityMap, ResultDoesNotDependOnThreadCount) {
  const SemanticMap map = synthetic_building({.width_px = 200, .height_px = 180, .objects = 40, .seed = 3});
  EXPECT_EQ(VisibilityMap::build(map, 0, {.threads = 1}), VisibilityMap::build(map, 0, {.threads = 2}));
  EXPECT_EQ(VisibilityMap::build(map, 0, {.threads = 1}), VisibilityMap::build(map, 0, {.threads = 5}));
}

TEST(VisibilityMap, RejectsBadConfigAndLevels) {
  const SemanticMap map = corridor_with("sink", 15, 2, 15, 2);
  EXPECT_THROW((void)VisibilityMap::build(map, 0, {.bins = 0}), Error);
  EXPECT_THROW((void)VisibilityMap::build(map, 0, {.bins = kMaxVisibilityBins + 1}), Error);
  EXPECT_THROW((void)VisibilityMap::build(map, 0, {.max_range_m = -1}), Error);
  EXPECT_THROW((void)VisibilityMap::build(map, 0, {.max_range_m = NAN}), Error);
  EXPECT_THROW((void)VisibilityMap::build(map, 1, {}), Error);
  SemanticMap no_grid = map;
  no_grid.levels[0].floor_plan.grid = OccupancyGrid();
  EXPECT_THROW((void)VisibilityMap::build(no_grid, 0, {}), Error);
}

TEST(VisibilityMap, InvertedRectanglesCountAsDrawn) {
  SemanticMap map = corridor_with("sink", 15, 2, 15, 2);
  Rect& r = map.levels[0].objects[0].rect;
  r = {r.x_max_m, r.y_max_m, r.x_min_m, r.y_min_m};
  EXPECT_TRUE(VisibilityMap::build(map, 0, {}).visible_bins(5, 2, cls(map, "sink")).test(0));
}

}  // namespace
}  // namespace floorcue::test
