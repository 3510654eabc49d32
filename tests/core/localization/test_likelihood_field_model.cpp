#include "core/localization/likelihood_field_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/localization/lidar_scan.hpp"

namespace floorcue {
namespace {

// 4 m x 2 m at 0.1 m, all free but the column of cells x in [1.0, 1.1) (cell centres x = 1.05).
OccupancyGrid likelihood_test_grid() {
  OccupancyGrid g(40, 20, 0.1, {0.0, 0.0}, 0);
  for (int row = 0; row < 20; ++row) g.set_value(10, row, 100);
  return g;
}

TEST(LikelihoodFieldModel, ScanWeightIsOnePlusTheSumOfCubedBeamProbabilities) {
  // nav2's defaults: z_hit 0.5, z_rand 0.5, sigma_hit 0.2 m, max_dist 2 m; range_max 10 m, so
  // z_rand / range_max = 0.05. From the pose (0.55, 1.05, 0), beam end points in base:
  //   (0.5, 0): (1.05, 1.05), on the wall, d = 0:          pz = 0.5 + 0.05 = 0.55
  //   (0.2, 0): (0.75, 1.05), 3 cells from it, d = 0.3 m:  pz = 0.5 exp(-0.09 / 0.08) + 0.05
  //                                                           = 0.5 * 0.324652 + 0.05 = 0.212326
  //   (3.0, 0): (3.55, 1.05), d = 2.5 m, truncated to 2:   pz = 0.5 exp(-50) + 0.05 = 0.05
  //   (9.0, 0): (9.55, 1.05), off the map: max_dist:       pz = 0.05
  // p = 1 + 0.55^3 + 0.212326^3 + 2 * 0.05^3 = 1 + 0.166375 + 0.0095721 + 0.00025 = 1.1761971.
  const LikelihoodFieldModel model(likelihood_test_grid(), LikelihoodFieldConfig{}, 10.0);
  BeamEnds ends;
  for (double x : {0.5, 0.2, 3.0, 9.0}) ends.push_back(x, 0.0);
  const Pose2 pose{0.55, 1.05, 0.0};
  EXPECT_NEAR(model.beam_probability(1.05, 1.05), 0.55, 1e-12);
  EXPECT_NEAR(model.beam_probability(0.75, 1.05), 0.212326, 1e-6);
  EXPECT_NEAR(model.beam_probability(9.55, 1.05), 0.05, 1e-12);
  EXPECT_NEAR(model.likelihood(pose, ends), 1.1761971, 1e-6);
  // Rotated by pi / 2 about the pose, the same end points land in free space along y: the beam
  // 0.5 m "ahead" is then at (0.55, 1.55), 0.5 m from the wall: pz = 0.5 exp(-0.25 / 0.08) + 0.05.
  BeamEnds one;
  one.push_back(0.5, 0.0);
  EXPECT_NEAR(model.likelihood({0.55, 1.05, std::numbers::pi / 2}, one),
              1.0 + std::pow(0.5 * std::exp(-0.25 / 0.08) + 0.05, 3), 1e-9);
  // Multiplied into the particle's weight.
  ParticleSet particles;
  particles.resize(2);
  particles.set_pose(0, pose);
  particles.set_pose(1, pose);
  particles.weight = {0.25, 0.75};
  model.reweight(particles, 1, 2, ends);
  EXPECT_DOUBLE_EQ(particles.weight[0], 0.25);
  EXPECT_NEAR(particles.weight[1], 0.75 * 1.1761971, 1e-6);
}

TEST(LikelihoodFieldModel, AnEmptyScanWeighsOne) {
  const LikelihoodFieldModel model(likelihood_test_grid(), LikelihoodFieldConfig{}, 10.0);
  EXPECT_DOUBLE_EQ(model.likelihood({0.55, 1.05, 0.0}, BeamEnds{}), 1.0);
}

TEST(ScanAssembler, CanDropReturnsAtRangeMaxAsNav2Does) {
  LogHeader header;
  header.lidars = {{"front", {0, 0, 0}, -0.1, 0.1, 3, 0.05, 10.0}};
  const ScanRecord scan{0.0, 0, {2.0, 10.0, 5.0}};
  ScanAssembler keep(header);
  ScanAssembler drop(header, true);
  EXPECT_EQ(keep.add(scan).at(0).ends.size(), 3U);  // range_max is a valid return otherwise
  const std::vector<MergedScan> dropped = drop.add(scan);
  ASSERT_EQ(dropped.at(0).ends.size(), 2U);
  EXPECT_NEAR(std::hypot(dropped[0].ends.x_m[1], dropped[0].ends.y_m[1]), 5.0, 1e-5);
}

}  // namespace
}  // namespace floorcue
