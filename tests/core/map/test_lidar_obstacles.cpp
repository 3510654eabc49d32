#include "core/map/lidar_obstacles.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace floorcue {
namespace {

// 12 x 8 cells of 0.1 m, origin (0, 0), free; cell (col, row) has its centre at
// x = 0.1 col + 0.05, y = 0.1 (7 - row) + 0.05. A wall in column `wall_col`.
OccupancyGrid grid_with_wall(int wall_col) {
  OccupancyGrid g(12, 8, 0.1, {0, 0}, 0);
  for (int row = 0; row < 8; ++row) g.set_value(wall_col, row, 100);
  return g;
}

TEST(PaintLidarObstacles, MarksTheCellsOfTheGrownRectangle) {
  const OccupancyGrid g = grid_with_wall(0);
  // x in [0.3, 0.6], y in [0.3, 0.5]: centres of columns 3..5, rows 3..4.
  const std::vector<Rect> rects{{0.3, 0.3, 0.6, 0.5}};
  const OccupancyGrid bare = paint_lidar_obstacles(g, rects, 0.0);
  for (int row = 0; row < 8; ++row) {
    for (int col = 1; col < 12; ++col) {
      const bool inside = col >= 3 && col <= 5 && row >= 3 && row <= 4;
      EXPECT_EQ(bare.value(col, row), inside ? 100 : 0) << col << "," << row;
    }
  }
  // Grown by 0.1 m: x in [0.2, 0.7], y in [0.2, 0.6]: columns 2..6, rows 2..5.
  const OccupancyGrid grown = paint_lidar_obstacles(g, rects, 0.1);
  EXPECT_EQ(grown.value(2, 2), 100);
  EXPECT_EQ(grown.value(6, 5), 100);
  EXPECT_EQ(grown.value(7, 3), 0);
  EXPECT_EQ(grown.value(4, 1), 0);
  EXPECT_EQ(g.value(4, 3), 0);  // the input is not changed
}

TEST(PaintLidarObstacles, TheMarginDoesNotCrossAWall) {
  // A cabinet against the wall in column 6 (x in [0.6, 0.7)), grown by 0.2 m: the grown
  // rectangle reaches column 7 behind the wall, which stays free.
  const OccupancyGrid g = grid_with_wall(6);
  const std::vector<Rect> rects{{0.3, 0.3, 0.6, 0.5}};
  const OccupancyGrid p = paint_lidar_obstacles(g, rects, 0.2);
  EXPECT_EQ(p.value(1, 3), 100);  // x = 0.15: in the margin on the free side
  EXPECT_EQ(p.value(6, 3), 100);  // the wall
  EXPECT_EQ(p.value(7, 3), 0);
  EXPECT_EQ(p.value(7, 2), 0);
}

TEST(PaintLidarObstacles, AThinRectangleStillMarksTheCellOfItsCentre) {
  const OccupancyGrid g = grid_with_wall(0);
  const std::vector<Rect> rects{{0.51, 0.31, 0.54, 0.34}};  // inside cell (5, 4), no centre
  const OccupancyGrid p = paint_lidar_obstacles(g, rects, 0.0);
  EXPECT_EQ(p.value(5, 4), 100);
  EXPECT_EQ(std::count(p.values().begin(), p.values().end(), 100), 8 + 1);
}

TEST(LidarObstacleRects, TakesTheObjectsOfFlaggedClassesOnly) {
  SemanticMap map;
  map.classes = default_classes();
  Level level;
  level.objects = {{1, "storage", {1, 1, 0, 0}},  // inverted: normalized
                   {2, "table", {2, 2, 3, 3}},
                   {3, "storage", {4, 4, 4, 5}},  // no area: left out
                   {4, "unknown", {5, 5, 6, 6}}};
  const std::vector<Rect> rects = lidar_obstacle_rects(map, level);
  ASSERT_EQ(rects.size(), 1U);
  EXPECT_EQ(rects[0], (Rect{0, 0, 1, 1}));
  map.find_class("table")->lidar_obstacle = true;
  EXPECT_EQ(lidar_obstacle_rects(map, level).size(), 2U);
}

TEST(DefaultClasses, OnlyStorageIsALidarObstacle) {
  for (const ObjectClass& c : default_classes()) EXPECT_EQ(c.lidar_obstacle, c.name == "storage") << c.name;
  EXPECT_TRUE(default_class_for("storage").lidar_obstacle);
  EXPECT_FALSE(default_class_for("cabinet").lidar_obstacle);
}

}  // namespace
}  // namespace floorcue
