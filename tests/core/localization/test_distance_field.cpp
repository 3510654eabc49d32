#include "core/localization/distance_field.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace floorcue {
namespace {

TEST(SquaredDistanceTransform1d, IsTheSquaredDistanceToTheNearestZero) {
  const double far = 1e20;
  std::vector<double> d;
  squared_distance_transform_1d({far, far, 0, far, far, far, 0, far}, d);
  EXPECT_EQ(d, (std::vector<double>{4, 1, 0, 1, 4, 1, 0, 1}));
  squared_distance_transform_1d({far, far}, d);
  EXPECT_GE(d[0], far);
}

TEST(DistanceField, MetricDistanceToOneObstacle) {
  // 10 x 10 cells of 0.05 m, one occupied cell at (col 2, row 3).
  OccupancyGrid g(10, 10, 0.05, {0, 0}, 0);
  g.set_value(2, 3, 100);
  const DistanceField f = DistanceField::build(g);
  EXPECT_FLOAT_EQ(f.distance_m(2, 3), 0.0F);
  EXPECT_FLOAT_EQ(f.distance_m(3, 3), 0.05F);
  EXPECT_FLOAT_EQ(f.distance_m(5, 7), static_cast<float>(5 * 0.05));  // 3-4-5 triangle
  EXPECT_NEAR(f.distance_m(9, 9), std::hypot(7, 6) * 0.05, 1e-6);
}

TEST(DistanceField, BoundaryModeMeasuresToTheSurfaceOfThickWalls) {
  // A 5 x 5 occupied block in a 9 x 9 free grid: its centre is 2 cells from the block's
  // boundary, 0 from an occupied cell. Unknown cells are never obstacles.
  OccupancyGrid g(9, 9, 0.1, {0, 0}, 0);
  for (int r = 2; r <= 6; ++r) {
    for (int c = 2; c <= 6; ++c) g.set_value(c, r, 100);
  }
  g.set_value(0, 0, -1);
  const DistanceField boundary = DistanceField::build(g, EdtObstacles::kBoundary);
  const DistanceField occupied = DistanceField::build(g, EdtObstacles::kOccupied);
  EXPECT_NEAR(boundary.distance_m(4, 4), 0.2, 1e-6);
  EXPECT_FLOAT_EQ(occupied.distance_m(4, 4), 0.0F);
  EXPECT_NEAR(boundary.distance_m(0, 4), 0.2, 1e-6);  // outside, both agree
  EXPECT_NEAR(occupied.distance_m(0, 4), 0.2, 1e-6);
  EXPECT_NEAR(occupied.distance_m(0, 0), std::hypot(2, 2) * 0.1, 1e-6);
}

TEST(DistanceField, NoObstacleIsInfinitelyFar) {
  const OccupancyGrid g(4, 3, 0.05, {0, 0}, 0);
  EXPECT_TRUE(std::isinf(DistanceField::build(g).distance_m(1, 1)));
}

}  // namespace
}  // namespace floorcue
