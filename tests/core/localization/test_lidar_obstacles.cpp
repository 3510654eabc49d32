// The beam-end model with LiDAR obstacle objects (ObjectClass::lidar_obstacle): their
// outlines join the walls in the distance transform (paper Sec. III-C; the paper's code
// paints its storage rectangles), so beams that end on a cabinet are explained.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <utility>

#include "core/localization/beam_end_model.hpp"
#include "core/localization/distance_field.hpp"
#include "core/map/lidar_obstacles.hpp"
#include "core/sim/ray_cast.hpp"
#include "core/sim/world.hpp"
#include "tests/core/localization/synthetic_world.hpp"

namespace floorcue {
namespace {

// 12 x 8 cells of 0.1 m, origin (0, 0), a wall in column 0, one storage object at
// x in [0.3, 0.6], y in [0.3, 0.5]: the cells whose centres it holds are columns 3..5 and rows
// 3..4 (row = 7 - floor(y / 0.1)).
SemanticMap cabinet_map() {
  SemanticMap map;
  map.classes = default_classes();
  Level level;
  level.floor_plan.grid = OccupancyGrid(12, 8, 0.1, {0, 0}, 0);
  for (int row = 0; row < 8; ++row) level.floor_plan.grid.set_value(0, row, 100);
  level.objects.push_back({1, "storage", {0.3, 0.3, 0.6, 0.5}});
  map.levels.push_back(std::move(level));
  return map;
}

TEST(LidarObstacleDistanceField, HandComputedCellsWithAndWithoutTheCabinet) {
  SemanticMap map = cabinet_map();
  const Level& level = map.levels[0];
  const DistanceField with = DistanceField::build(lidar_obstacle_grid(map, level, 0.0));
  // Cell (8, 3): 8 cells from the wall, 3 from the cabinet's right column (5).
  EXPECT_NEAR(with.distance_m(8, 3), 0.3, 1e-6);
  EXPECT_NEAR(with.distance_m(4, 1), 0.2, 1e-6);  // two rows above the cabinet's top row (3)
  EXPECT_FLOAT_EQ(with.distance_m(4, 3), 0.0F);   // a two-cell-thick block is all boundary
  EXPECT_NEAR(with.distance_m(11, 7), std::hypot(6, 3) * 0.1, 1e-6);
  // Grown by 0.1 m: columns 2..6, rows 2..5; inside, the outline (not the block) counts.
  const DistanceField grown = DistanceField::build(lidar_obstacle_grid(map, level, 0.1));
  EXPECT_NEAR(grown.distance_m(8, 3), 0.2, 1e-6);
  EXPECT_NEAR(grown.distance_m(4, 3), 0.1, 1e-6);
  // Without the flag the cabinet is not there: distances are to the wall in column 0.
  map.find_class("storage")->lidar_obstacle = false;
  const DistanceField without = DistanceField::build(lidar_obstacle_grid(map, level, 0.1));
  EXPECT_NEAR(without.distance_m(8, 3), 0.8, 1e-6);
  EXPECT_NEAR(without.distance_m(4, 1), 0.4, 1e-6);
  EXPECT_NEAR(without.distance_m(4, 3), 0.4, 1e-6);
}

// A 360-degree scan (1 degree steps, 10 m range) from `pose` in the simulator's world: the
// office of the localizer tests with only its storage cabinet as furniture (office B, x in
// [4.2, 4.8], y in [2.3, 3.3]).
BeamEnds simulated_scan(const sim::World& world, const Pose2& pose) {
  BeamEnds ends;
  for (int k = 0; k < 360; ++k) {
    const double a = k * std::numbers::pi / 180.0;
    const double r = sim::cast_ray(world.lidar_grid, {pose.x_m, pose.y_m}, pose.yaw_rad + a, 10.0);
    if (std::isnan(r)) continue;
    ends.push_back(r * std::cos(a), r * std::sin(a));
  }
  return ends;
}

TEST(LidarObstacleBeamEnd, AScanNextToACabinetFitsTheTruePoseBetterWithTheFlag) {
  SemanticMap map = test::make_office_map();
  std::erase_if(map.levels[0].objects,
                [](const Object& o) { return o.class_name != "door" && o.class_name != "storage"; });
  Rng rng = Rng::for_stream(1, 1);
  const sim::World world = sim::make_world(map, 0, sim::WorldConfig::exact(), rng);
  const Level& level = map.levels[0];
  const Pose2 truth{5.3, 2.8, 0.4};  // 0.5 m right of the cabinet
  const BeamEnds ends = simulated_scan(world, truth);
  ASSERT_GT(ends.size(), 300U);

  // The paper's sigma and r_max (0.3 m, 0.75 m), which the figures below are worked out for.
  BeamEndConfig config;
  config.sigma_obs_m = 0.3;
  config.r_max_m = 0.75;
  const auto models = [&](double margin_m) {
    map.find_class("storage")->lidar_obstacle = true;
    BeamEndModel with(lidar_obstacle_grid(map, level, margin_m), config);
    map.find_class("storage")->lidar_obstacle = false;
    BeamEndModel without(lidar_obstacle_grid(map, level, margin_m), config);
    return std::pair(std::move(with), std::move(without));
  };
  // The default margin puts the outline 0.15 m outside the cabinet: the quarter of the beams
  // that end on it are 0.1 m from the outline's cells, against 0.75 m (r_max) from the nearest
  // wall without the flag. The geometric mean over all beams: about exp(0.75) = 2 times.
  const auto [with, without] = models(kDefaultLidarObstacleMarginM);
  EXPECT_GT(with.likelihood(truth, ends), 1.5 * without.likelihood(truth, ends));
  // With the rectangle exactly the cabinet (margin 0), the true pose explains the scan better
  // than poses 0.1 and 0.2 m off across the cabinet's face (x: the face at x = 4.8 is what the
  // robot sees of it), by more than without the flag. (A margin biases the best fit away from
  // the cabinet by up to the margin, so this compares at margin 0; along the face, y, the
  // cabinet adds no constraint.)
  const auto [exact, none] = models(0.0);
  for (const double dx_m : {-0.2, -0.1, 0.1, 0.2}) {
    const Pose2 off{truth.x_m + dx_m, truth.y_m, truth.yaw_rad};
    const double ratio_with = exact.likelihood(truth, ends) / exact.likelihood(off, ends);
    const double ratio_without = none.likelihood(truth, ends) / none.likelihood(off, ends);
    EXPECT_GT(ratio_with, 1.0) << dx_m;
    EXPECT_GT(ratio_with, ratio_without) << dx_m;
  }
}

}  // namespace
}  // namespace floorcue
