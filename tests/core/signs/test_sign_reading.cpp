#include "core/signs/sign_reading.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace floorcue {
namespace {

// A 6 x 4 m room at 0.1 m per cell, walls one cell thick all round, and a 0.2 m pillar.
// The sign hangs on the west wall's inner face (x = 0.1), at mid-height y = 2, facing east.
struct Room {
  OccupancyGrid grid{60, 40, 0.1, {0, 0}, 0};
  Sign sign{1, -1, "Lab", {0.1, 2.0}, 0.0};
  Room() {
    for (int c = 0; c < 60; ++c) {
      grid.set_value(c, 0, 100);
      grid.set_value(c, 39, 100);
    }
    for (int r = 0; r < 40; ++r) {
      grid.set_value(0, r, 100);
      grid.set_value(59, r, 100);
    }
    // Pillar over x in [2.0, 2.2], y in [0.6, 0.8] (rows count from the top).
    for (int c = 20; c < 22; ++c)
      for (int r = 32; r < 34; ++r) grid.set_value(c, r, 100);
  }
};

TEST(SignReading, ReadableInFrontWithinRangeAndAngle) {
  const Room room;
  const SignReadingConfig config;  // 4 m, 60 degrees
  EXPECT_TRUE(can_read(room.grid, room.sign, {2.0, 2.0}, config));
  EXPECT_TRUE(can_read(room.grid, room.sign, {3.9, 2.05}, config));   // 3.8 m away
  EXPECT_FALSE(can_read(room.grid, room.sign, {4.3, 2.05}, config));  // 4.2 m: too far
  EXPECT_FALSE(can_read(room.grid, room.sign, {0.5, 2.05}, config));  // 0.4 m: too close to fit the image
  // 1 m east and 1.5 m north: 56 degrees off the normal; 1 m east and 1.85 m south: 62.
  EXPECT_TRUE(can_read(room.grid, room.sign, {1.1, 3.5}, config));
  EXPECT_FALSE(can_read(room.grid, room.sign, {1.1, 0.15}, {4.0, std::numbers::pi / 3 - 0.01}));
}

TEST(SignReading, PillarsHideIt) {
  const Room room;
  const SignReadingConfig wide{10.0, 1.5};
  // Beyond the pillar's centre (2.1, 0.7) on the line from the sign's front: hidden.
  const Point2 front = sign_front(room.sign, 0.1);
  const Point2 behind = front + 1.3 * (Point2(2.1, 0.7) - front);
  EXPECT_FALSE(can_read(room.grid, room.sign, behind, wide));
  EXPECT_TRUE(can_read(room.grid, room.sign, behind + Point2(0, 0.6), wide));  // clear of it
  // The sign faces east: a reader west of its wall's face cannot read it, whatever the range.
  Sign west = room.sign;
  west.facing_rad = std::numbers::pi;
  EXPECT_FALSE(can_read(room.grid, west, {2.0, 2.0}, wide));
}

TEST(SignReading, ReadableCellsAreFreeAndInFront) {
  const Room room;
  const std::vector<size_t> cells = readable_cells(room.grid, room.sign, {});
  ASSERT_FALSE(cells.empty());
  size_t in_half_disc = 0;
  for (int r = 0; r < room.grid.height_px(); ++r) {
    for (int c = 0; c < room.grid.width_px(); ++c) {
      const Point2 p = room.grid.cell_center(c, r);
      const bool listed = std::binary_search(cells.begin(), cells.end(), room.grid.index(c, r));
      if (listed) {
        EXPECT_TRUE(room.grid.is_free(c, r));
        EXPECT_GT(p.x(), room.sign.position.x());
        EXPECT_LE((p - room.sign.position).norm(), 4.0);
        EXPECT_GE((p - room.sign.position).norm(), 0.5);
      }
      // A free cell of the 60-degree sector 0.5-3 m away that the pillar cannot hide (north
      // half) must be listed.
      const Point2 d = p - room.sign.position;
      if (room.grid.is_free(c, r) && d.norm() < 3.0 && d.norm() > 0.5 && d.y() > 0 && std::atan2(d.y(), d.x()) < 1.0) {
        ++in_half_disc;
        EXPECT_TRUE(listed) << p.transpose();
      }
    }
  }
  EXPECT_GT(in_half_disc, 300u);
}

}  // namespace
}  // namespace floorcue
