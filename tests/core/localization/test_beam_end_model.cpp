#include "core/localization/beam_end_model.hpp"
#include "tests/support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace floorcue {
namespace {

using test::kPi;

// 40 x 40 cells of 0.05 m (2 m x 2 m, origin (0, 0)); a wall along column 30 (x in
// [1.5, 1.55), cell centres x = 1.525).
OccupancyGrid wall_grid() {
  OccupancyGrid g(40, 40, 0.05, {0, 0}, 0);
  for (int row = 0; row < 40; ++row) g.set_value(30, row, 100);
  return g;
}

const BeamEndConfig kConfig{0.3, 0.75, EdtObstacles::kBoundary};
const double kNorm = 1.0 / (std::sqrt(2 * kPi) * 0.3);

double eq1(double d_m) { return kNorm * std::exp(-d_m * d_m / (2 * 0.3 * 0.3)); }

TEST(BeamEndModel, OneBeamIsEquationOne) {
  const BeamEndModel m(wall_grid(), kConfig);
  EXPECT_NEAR(m.beam_likelihood(1.525, 1.0), eq1(0.0), 1e-6);
  // 4 cells (0.2 m) in front of the wall.
  EXPECT_NEAR(m.beam_likelihood(1.325, 1.0), eq1(0.2), 1e-6);
  // 1.2 m from the wall: truncated at r_max = 0.75 m.
  EXPECT_NEAR(m.beam_likelihood(0.325, 1.0), eq1(0.75), 1e-6);
  // Off the map: r_max too.
  EXPECT_NEAR(m.beam_likelihood(-3.0, 1.0), eq1(0.75), 1e-6);
}

TEST(BeamEndModel, ScanLikelihoodIsTheGeometricMeanOfTheBeams) {
  const BeamEndModel m(wall_grid(), kConfig);
  // Robot at (1.025, 1.025) facing +x: beams 0.5 m ahead (on the wall) and 0.3 m ahead.
  BeamEnds ends;
  ends.push_back(0.5, 0.0);
  ends.push_back(0.3, 0.0);
  const double p = m.likelihood({1.025, 1.025, 0.0}, ends);
  EXPECT_NEAR(p, std::sqrt(eq1(0.0) * eq1(0.2)), 1e-6);  // Eq. (6)
  // Turned by pi, both beam ends land 0.5 and 0.3 m behind: 1.025 - 0.5 = 0.525 is 1.0 m from the wall.
  EXPECT_NEAR(m.likelihood({1.025, 1.025, kPi}, ends), eq1(0.75), 1e-6);
  EXPECT_LT(m.likelihood({1.025, 1.025, kPi}, ends), p);
}

TEST(BeamEndModel, RotatesBeamsWithTheParticle) {
  // A wall along row 5 from the top (y in [1.7, 1.75), centre 1.725); robot at (1.0, 1.225)
  // facing +y, beam 0.5 m forward hits it.
  OccupancyGrid g(40, 40, 0.05, {0, 0}, 0);
  for (int col = 0; col < 40; ++col) g.set_value(col, 5, 100);
  const BeamEndModel m(g, kConfig);
  BeamEnds ends;
  ends.push_back(0.5, 0.0);
  EXPECT_NEAR(m.likelihood({1.0, 1.225, kPi / 2}, ends), eq1(0.0), 1e-6);
}

TEST(BeamEndModel, ReweightMultipliesTheWeights) {
  const BeamEndModel m(wall_grid(), kConfig);
  BeamEnds ends;
  ends.push_back(0.5, 0.0);
  ParticleSet ps;
  ps.resize(2);
  ps.set_pose(0, {1.025, 1.025, 0.0});
  ps.set_pose(1, {0.825, 1.025, 0.0});
  ps.weight = {0.25, 0.75};
  m.reweight(ps, 0, 2, ends);
  EXPECT_NEAR(ps.weight[0], 0.25 * eq1(0.0), 1e-6);
  EXPECT_NEAR(ps.weight[1], 0.75 * eq1(0.2), 1e-6);
}

}  // namespace
}  // namespace floorcue
