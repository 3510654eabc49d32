// MAPhisto pixel rectangles <-> world rectangles (maphisto.hpp): positions are inclusive pixel
// indices (column, row; top-left origin), placed by the map_server convention.
#include <gtest/gtest.h>

#include <random>

#include "core/map/maphisto.hpp"

namespace floorcue {
namespace {

// The fixture's frame: 40 x 30 px at 0.1 m/px, origin (-1, -2): column u spans
// x in [-1 + 0.1 u, -1 + 0.1 (u + 1)), row v spans y in [-2 + 0.1 (29 - v), -2 + 0.1 (30 - v)).
OccupancyGrid fixture_grid() { return OccupancyGrid(40, 30, 0.1, {-1.0, -2.0}); }

void expect_rect_near(const Rect& got, const Rect& want) {
  EXPECT_NEAR(got.x_min_m, want.x_min_m, 1e-12);
  EXPECT_NEAR(got.y_min_m, want.y_min_m, 1e-12);
  EXPECT_NEAR(got.x_max_m, want.x_max_m, 1e-12);
  EXPECT_NEAR(got.y_max_m, want.y_max_m, 1e-12);
}

TEST(MaphistoPixels, InclusiveRectangleCoversBothEndPixels) {
  const OccupancyGrid g = fixture_grid();
  // Columns 5..15: x from -1 + 0.5 to -1 + 1.6; rows 4..8: y from -2 + (30 - 9) 0.1 to -2 + (30 - 4) 0.1.
  expect_rect_near(maphisto_pixels_to_world({5, 4, 15, 8}, g), {-0.5, 0.1, 0.6, 0.6});
  // One pixel, the top-left one.
  expect_rect_near(maphisto_pixels_to_world({0, 0, 0, 0}, g), {-1.0, 0.9, -0.9, 1.0});
  // The whole image is [0, 0, W - 1, H - 1].
  expect_rect_near(maphisto_pixels_to_world({0, 0, 39, 29}, g), g.bounds());
}

TEST(MaphistoPixels, InvertedRectangleMeansTheSamePixels) {
  const OccupancyGrid g = fixture_grid();
  EXPECT_EQ(maphisto_pixels_to_world({15, 8, 5, 4}, g), maphisto_pixels_to_world({5, 4, 15, 8}, g));
  EXPECT_EQ(maphisto_pixels_to_world({15, 4, 5, 8}, g), maphisto_pixels_to_world({5, 4, 15, 8}, g));
}

TEST(MaphistoPixels, WorldRectangleSnapsToNearestPixelCorners) {
  const OccupancyGrid g = fixture_grid();
  EXPECT_EQ(world_to_maphisto_pixels({-0.5, 0.1, 0.6, 0.6}, g), (PixelRect{5, 4, 15, 8}));
  // Edges 0.04 m (less than half a pixel) off snap back.
  EXPECT_EQ(world_to_maphisto_pixels({-0.46, 0.14, 0.56, 0.64}, g), (PixelRect{5, 4, 15, 8}));
  // Inverted input is normalized first.
  EXPECT_EQ(world_to_maphisto_pixels({0.6, 0.6, -0.5, 0.1}, g), (PixelRect{5, 4, 15, 8}));
  // A rectangle thinner than a pixel still gets one: x in [-0.52, -0.50] -> column 5;
  // y in [0.12, 0.14] -> row 30 - 21.4 = 8.6 -> 9.
  EXPECT_EQ(world_to_maphisto_pixels({-0.52, 0.12, -0.50, 0.14}, g), (PixelRect{5, 9, 5, 9}));
  // Outside the image stays outside (no clamping): column -3 and 41.
  EXPECT_EQ(world_to_maphisto_pixels({-1.3, 0.0, 3.2, 0.5}, g), (PixelRect{-3, 5, 41, 9}));
}

TEST(MaphistoPixels, PixelsRoundTripExactlyOnUnroundFrames) {
  // JMap's frame and two others; every pixel rectangle survives pixels -> world -> pixels.
  const OccupancyGrid grids[] = {OccupancyGrid(521, 551, 0.05, {-13.9155, -24.59537}),
                                 OccupancyGrid(97, 61, 0.025, {3.3333, -0.7}),
                                 OccupancyGrid(300, 200, 0.1, {-1234.56789, 987.654321})};
  std::mt19937 rng(7);
  for (const OccupancyGrid& g : grids) {
    std::uniform_int_distribution<int> col(-5, g.width_px() + 5);
    std::uniform_int_distribution<int> row(-5, g.height_px() + 5);
    for (int i = 0; i < 2000; ++i) {
      const int a = col(rng), b = col(rng), c = row(rng), d = row(rng);
      const PixelRect px{std::min(a, b), std::min(c, d), std::max(a, b), std::max(c, d)};
      ASSERT_EQ(world_to_maphisto_pixels(maphisto_pixels_to_world(px, g), g), px);
    }
  }
}

}  // namespace
}  // namespace floorcue
