#include "core/signs/sign_snap.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace floorcue {
namespace {

// 4 x 3 m at 0.1 m per cell, all free but for a wall two cells thick, x in [2.0, 2.2],
// from y = 0.5 to the top (rows count from the top: y in [0.5, 3] is rows 0..24).
OccupancyGrid wall_grid() {
  OccupancyGrid grid{40, 30, 0.1, {0, 0}, 0};
  for (int r = 0; r < 25; ++r) {
    grid.set_value(20, r, 100);
    grid.set_value(21, r, 100);
  }
  return grid;
}

TEST(SignSnap, ClickBesideAWallGoesOntoItsFaceFacingTheClick) {
  const OccupancyGrid grid = wall_grid();
  const std::optional<SignPose> west = snap_sign_to_wall(grid, {1.7, 1.23});
  ASSERT_TRUE(west.has_value());
  EXPECT_NEAR(west->position.x(), 2.0, 1e-9);
  EXPECT_NEAR(west->position.y(), 1.23, 1e-9);  // along the wall it stays where clicked
  EXPECT_NEAR(std::cos(west->facing_rad), -1.0, 1e-9);

  const std::optional<SignPose> east = snap_sign_to_wall(grid, {2.6, 2.0});
  ASSERT_TRUE(east.has_value());
  EXPECT_NEAR(east->position.x(), 2.2, 1e-9);
  EXPECT_NEAR(east->facing_rad, 0.0, 1e-12);
}

TEST(SignSnap, ClickBelowTheWallsEndGoesOntoItsEndFacingDown) {
  const OccupancyGrid grid = wall_grid();
  const std::optional<SignPose> pose = snap_sign_to_wall(grid, {2.12, 0.3});
  ASSERT_TRUE(pose.has_value());
  EXPECT_NEAR(pose->position.x(), 2.12, 1e-9);
  EXPECT_NEAR(pose->position.y(), 0.5, 1e-9);
  EXPECT_NEAR(pose->facing_rad, -std::numbers::pi / 2, 1e-9);
}

TEST(SignSnap, ClickInsideAWallGoesToItsNearerFace) {
  const OccupancyGrid grid = wall_grid();
  const std::optional<SignPose> pose = snap_sign_to_wall(grid, {2.16, 1.5});
  ASSERT_TRUE(pose.has_value());
  EXPECT_NEAR(pose->position.x(), 2.2, 1e-9);
  EXPECT_NEAR(pose->facing_rad, 0.0, 1e-12);
}

TEST(SignSnap, NothingWhenNoWallIsWithinReach) {
  const OccupancyGrid grid = wall_grid();
  EXPECT_FALSE(snap_sign_to_wall(grid, {1.4, 1.0}).has_value());  // 0.6 m from the wall
  EXPECT_TRUE(snap_sign_to_wall(grid, {1.4, 1.0}, 0.7).has_value());
}

TEST(SignSnap, UnknownCellsAreNoWall) {
  OccupancyGrid grid{20, 20, 0.1, {0, 0}, 0};
  for (int r = 0; r < 20; ++r) grid.set_value(10, r, -1);
  EXPECT_FALSE(snap_sign_to_wall(grid, {0.9, 1.0}).has_value());
}

}  // namespace
}  // namespace floorcue
