#include "core/map/occupancy_grid.hpp"

#include <gtest/gtest.h>

namespace floorcue {
namespace {

// A 4 x 3 grid at 0.5 m/px whose origin (lower-left corner of the bottom-left pixel) is at
// (-1, 2). Columns span x in [-1, 1), rows span y in [2, 3.5) with row 0 on top.
OccupancyGrid small_grid() { return OccupancyGrid(4, 3, 0.5, {-1.0, 2.0}); }

TEST(OccupancyGrid, WorldToCellFollowsMapServerConvention) {
  const OccupancyGrid g = small_grid();
  // Just inside the origin corner: bottom-left pixel = column 0, row H-1 = 2.
  EXPECT_EQ(g.world_to_cell({-0.99, 2.01}), Eigen::Vector2i(0, 2));
  // Top-right pixel.
  EXPECT_EQ(g.world_to_cell({0.99, 3.49}), Eigen::Vector2i(3, 0));
  // x = 0 is the boundary between column 1 and 2: floor((0 - -1) / 0.5) = 2.
  EXPECT_EQ(g.world_to_cell({0.0, 2.6}), Eigen::Vector2i(2, 1));
  // Outside: left of the origin gives column -1, above the top gives row -1.
  EXPECT_EQ(g.world_to_cell({-1.2, 3.6}), Eigen::Vector2i(-1, -1));
}

TEST(OccupancyGrid, CellCenterIsHalfAPixelIn) {
  const OccupancyGrid g = small_grid();
  // (ox + (u + 1/2) res, oy + (H - v - 1/2) res)
  EXPECT_DOUBLE_EQ(g.cell_center(0, 2).x(), -0.75);
  EXPECT_DOUBLE_EQ(g.cell_center(0, 2).y(), 2.25);
  EXPECT_DOUBLE_EQ(g.cell_center(3, 0).x(), 0.75);
  EXPECT_DOUBLE_EQ(g.cell_center(3, 0).y(), 3.25);
}

TEST(OccupancyGrid, CellCenterRoundTripsThroughWorldToCell) {
  const OccupancyGrid g(37, 23, 0.05, {-13.9155, -24.59537});
  for (int row = 0; row < g.height_px(); ++row) {
    for (int col = 0; col < g.width_px(); ++col) {
      ASSERT_EQ(g.world_to_cell(g.cell_center(col, row)), Eigen::Vector2i(col, row));
    }
  }
}

TEST(OccupancyGrid, CornersSpanTheGrid) {
  const OccupancyGrid g = small_grid();
  EXPECT_DOUBLE_EQ(g.corner(0, 3).x(), -1.0);  // lower-left = origin
  EXPECT_DOUBLE_EQ(g.corner(0, 3).y(), 2.0);
  EXPECT_DOUBLE_EQ(g.corner(4, 0).x(), 1.0);  // upper-right
  EXPECT_DOUBLE_EQ(g.corner(4, 0).y(), 3.5);
  const Eigen::Vector2d px = g.world_to_pixel({0.25, 2.75});
  EXPECT_DOUBLE_EQ(px.x(), 2.5);
  EXPECT_DOUBLE_EQ(px.y(), 1.5);
  const Rect b = g.bounds();
  EXPECT_EQ(b, (Rect{-1.0, 2.0, 1.0, 3.5}));
}

TEST(OccupancyGrid, ClassifiesOccupancyValues) {
  EXPECT_EQ(OccupancyGrid::classify(-1), CellState::kUnknown);
  EXPECT_EQ(OccupancyGrid::classify(0), CellState::kFree);
  EXPECT_EQ(OccupancyGrid::classify(49), CellState::kFree);
  EXPECT_EQ(OccupancyGrid::classify(50), CellState::kOccupied);
  EXPECT_EQ(OccupancyGrid::classify(100), CellState::kOccupied);
}

}  // namespace
}  // namespace floorcue
