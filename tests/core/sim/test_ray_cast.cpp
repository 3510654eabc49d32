#include "core/sim/ray_cast.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/localization/random.hpp"
#include "tests/core/localization/synthetic_world.hpp"
#include "tests/core/sim/reference_ray_march.hpp"

namespace floorcue::sim {
namespace {

TEST(RayCast, AgreesWithFineRayMarchingOnRandomRays) {
  const SemanticMap map = test::make_office_map();
  const OccupancyGrid& g = map.levels[0].floor_plan.grid;
  Rng rng(7);
  int compared = 0;
  for (int i = 0; i < 2000; ++i) {
    const Point2 from(rng.uniform(0.2, 11.8), rng.uniform(0.2, 7.8));
    const Eigen::Vector2i c = g.world_to_cell(from);
    if (!g.is_free(c.x(), c.y())) continue;
    const double angle = rng.uniform(-3.2, 3.2);
    const double fast = cast_ray(g, from, angle, 30.0);
    const double slow = test::march_ray(g, from, angle, 30.0);
    ASSERT_EQ(std::isnan(fast), std::isnan(slow)) << "ray " << i;
    if (!std::isnan(fast)) {
      EXPECT_NEAR(fast, slow, 0.0011)
          << "ray " << i << " from (" << from.x() << ", " << from.y() << ") at " << angle;
      ++compared;
    }
  }
  EXPECT_GT(compared, 1000);
}

TEST(RayCast, AxisAlignedRaysHitTheWallFace) {
  const SemanticMap map = test::make_office_map();
  const OccupancyGrid& g = map.levels[0].floor_plan.grid;
  // Office A spans x in [0, 4] (wall cells from x = 3.95); from (2, 5) the east wall is ~1.95 m away.
  EXPECT_NEAR(cast_ray(g, {2.0, 5.0}, 0.0, 30.0), 1.95, 0.051);
  EXPECT_NEAR(cast_ray(g, {2.0, 5.0}, std::numbers::pi, 30.0), 2.0, 0.051);
  EXPECT_TRUE(std::isnan(cast_ray(g, {2.0, 5.0}, 0.0, 1.0)));  // beyond max range
}

TEST(RayCast, DiscDistance) {
  EXPECT_NEAR(ray_disc_distance({0, 0}, {1, 0}, {3, 0}, 0.5), 2.5, 1e-12);
  EXPECT_TRUE(std::isinf(ray_disc_distance({0, 0}, {1, 0}, {-3, 0}, 0.5)));  // behind
  EXPECT_TRUE(std::isinf(ray_disc_distance({0, 0}, {1, 0}, {3, 1}, 0.5)));   // passes beside
  EXPECT_EQ(ray_disc_distance({3, 0}, {1, 0}, {3, 0}, 0.5), 0.0);            // inside
}

}  // namespace
}  // namespace floorcue::sim
