#include "core/localization/particle_init.hpp"

#include <gtest/gtest.h>

#include "tests/core/localization/synthetic_world.hpp"

namespace floorcue {
namespace {

TEST(CellSampler, DrawsOnlyFreeCells) {
  const SemanticMap map = test::make_office_map(0.1);
  const OccupancyGrid& g = map.levels[0].floor_plan.grid;
  const CellSampler s = CellSampler::free_cells(g);
  Rng rng(4);
  for (int i = 0; i < 5000; ++i) {
    const Pose2 p = s.sample(rng);
    const Eigen::Vector2i c = g.world_to_cell({p.x_m, p.y_m});
    ASSERT_TRUE(g.is_free(c.x(), c.y())) << p.x_m << ", " << p.y_m;
    ASSERT_GT(p.yaw_rad, -std::numbers::pi);
    ASSERT_LE(p.yaw_rad, std::numbers::pi);
  }
}

TEST(CellSampler, CategoryRoomsOnlyAndNoLoopForAnEmptyCategory) {
  const SemanticMap map = test::make_office_map(0.1);
  const OccupancyGrid& g = map.levels[0].floor_plan.grid;
  const CellSampler offices = CellSampler::free_cells_in_category(g, map.levels[0], "office");
  ASSERT_FALSE(offices.empty());
  Rng rng(1);
  bool saw_a = false, saw_b = false;
  for (int i = 0; i < 2000; ++i) {
    const Pose2 p = offices.sample(rng);
    ASSERT_GT(p.y_m, 2.0);
    ASSERT_LT(p.x_m, 8.0);
    (p.x_m < 4.0 ? saw_a : saw_b) = true;
  }
  EXPECT_TRUE(saw_a && saw_b);
  // No room of category "reception": an empty sampler, immediately (never a search).
  EXPECT_TRUE(CellSampler::free_cells_in_category(g, map.levels[0], "reception").empty());
}

TEST(InitGaussian, SpreadsAroundTheMean) {
  ParticleSet p;
  Rng rng(2);
  init_gaussian(p, 20000, {1.0, -2.0, 3.1}, {0.1, 0.2, 0.05}, rng);
  double sx = 0, sy = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    sx += p.x_m[i];
    sy += p.y_m[i];
    ASSERT_LE(std::abs(p.yaw_rad[i]), std::numbers::pi);
  }
  EXPECT_NEAR(sx / 20000, 1.0, 0.005);
  EXPECT_NEAR(sy / 20000, -2.0, 0.01);
  EXPECT_DOUBLE_EQ(p.weight[0], 1.0 / 20000);
}

}  // namespace
}  // namespace floorcue
