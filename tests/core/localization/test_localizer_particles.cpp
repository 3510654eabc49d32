// The localizer's particle set as docs/localizer.md describes it: the size KLD-sampling gives it
// and the statistics of those sizes, the global restart when every particle has weight 0, and
// motion noise that does not depend on the odometry rate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/localization/localizer.hpp"
#include "tests/core/localization/synthetic_world.hpp"

namespace floorcue {
namespace {

using test::office_world;
using test::simulate_office_route;

const OccupancyGrid& grid() { return office_world().map.levels[0].floor_plan.grid; }

bool in_free_cell(const ParticleSet& p, size_t i) {
  const Eigen::Vector2i c = grid().world_to_cell({p.x_m[i], p.y_m[i]});
  return grid().is_free(c.x(), c.y());
}

// Sample standard deviations of x, y and yaw (about the circular mean), equal weights.
Pose2 spread(const ParticleSet& p) {
  const auto n = static_cast<double>(p.size());
  const double mx = std::accumulate(p.x_m.begin(), p.x_m.end(), 0.0) / n;
  const double my = std::accumulate(p.y_m.begin(), p.y_m.end(), 0.0) / n;
  double s = 0.0, c = 0.0;
  for (double yaw : p.yaw_rad) s += std::sin(yaw), c += std::cos(yaw);
  const double myaw = std::atan2(s, c);
  double vx = 0.0, vy = 0.0, vyaw = 0.0;
  for (size_t i = 0; i < p.size(); ++i) {
    vx += (p.x_m[i] - mx) * (p.x_m[i] - mx);
    vy += (p.y_m[i] - my) * (p.y_m[i] - my);
    const double d = wrap_angle(p.yaw_rad[i] - myaw);
    vyaw += d * d;
  }
  return {std::sqrt(vx / (n - 1)), std::sqrt(vy / (n - 1)), std::sqrt(vyaw / (n - 1))};
}

// KLD-sampling draws from its own stream: where the set keeps every
// particle (here never more than min_particles), the filter draws exactly what plain
// low-variance resampling draws, so the estimates are bit for bit the same.
TEST(LocalizerKld, WhereTheSetKeepsEveryParticleTheRunIsThatOfPlainResampling) {
  const auto records =
      simulate_office_route({{6.0, 4.0}, {6.0, 5.5}, {5.0, 5.5}, {5.0, 3.5}}, std::numbers::pi / 2);
  std::vector<std::vector<Pose2>> estimates;
  size_t resamplings = 0;
  for (bool kld : {true, false}) {
    LocalizerConfig c;
    c.method = Method::kSmcl;
    c.particles = 2000;
    c.seed = 5;
    ASSERT_EQ(c.resampling.kld.min_particles, 2000U);  // the default
    c.resampling.kld.enabled = kld;
    Localizer loc(office_world().map, 0, office_world().rig, c, &office_world().visibility);
    std::vector<Pose2>& e = estimates.emplace_back();
    loc.on_update = [&](const FilterUpdate&) { e.push_back(loc.estimate().pose); };
    for (const LogRecord& r : records) loc.process(r);
    loc.finish();
    resamplings = loc.stats().resamplings;
  }
  ASSERT_GT(resamplings, 5U);
  ASSERT_GT(estimates[0].size(), 20U);
  EXPECT_EQ(estimates[0], estimates[1]);
}

TEST(LocalizerKld, ManyParticlesWhileGlobalFewWhileTrackingAndTheStatsSayHowMany) {
  // Global smcl in office B (the semantic cues pick it over the congruent office A).
  const auto records =
      simulate_office_route({{6.0, 4.0}, {6.0, 5.5}, {5.0, 5.5}, {5.0, 3.5}}, std::numbers::pi / 2);
  LocalizerConfig c;
  c.method = Method::kSmcl;
  c.particles = 5000;
  c.seed = 3;
  c.resampling.kld.enabled = true;
  c.resampling.kld.min_particles = 300;
  Localizer loc(office_world().map, 0, office_world().rig, c, &office_world().visibility);
  std::vector<size_t> sizes;  // the set's size after each correction, counted here
  loc.on_update = [&](const FilterUpdate&) { sizes.push_back(loc.particles().size()); };
  Pose2 truth;
  for (const LogRecord& r : records) {
    if (const auto* gt = std::get_if<GroundTruthRecord>(&r)) truth = gt->pose;
    loc.process(r);
  }
  loc.finish();
  ASSERT_GT(sizes.size(), 20U);
  // Spread over the whole map (more than 5000 bins of 0.5 m x 10 degrees): the configured most.
  EXPECT_EQ(sizes.front(), 5000U);
  // Tracking, the cloud fits in a few bins, whose bound (66 for 2, 114 for 4) is below the least.
  EXPECT_EQ(sizes.back(), 300U);
  const Pose2& e = loc.estimate().pose;
  EXPECT_LT(std::hypot(e.x_m - truth.x_m, e.y_m - truth.y_m), 0.3);
  // The statistics `floorcue localize` prints are those of the sizes seen here.
  const LocalizerStats& s = loc.stats();
  EXPECT_EQ(s.lidar_updates + s.semantic_updates, sizes.size());
  EXPECT_EQ(s.particles_min, *std::min_element(sizes.begin(), sizes.end()));
  EXPECT_EQ(s.particles_max, *std::max_element(sizes.begin(), sizes.end()));
  EXPECT_EQ(s.particles_sum, std::accumulate(sizes.begin(), sizes.end(), size_t{0}));
  EXPECT_DOUBLE_EQ(s.particles_mean(),
                   static_cast<double>(s.particles_sum) / static_cast<double>(sizes.size()));
  EXPECT_LT(s.particles_mean(), 2500.0);  // most of the log is tracking
}

TEST(LocalizerKld, WithoutKldEveryCorrectionKeepsTheConfiguredCount) {
  const auto records = simulate_office_route({{1.0, 1.0}, {3.0, 1.0}}, 0.0);
  LocalizerConfig c;
  c.method = Method::kMcl;
  c.particles = 700;
  c.initial_pose = InitialPose{{1.0, 1.0, 0.0}, {0.1, 0.1, 0.05}};
  Localizer loc(office_world().map, 0, office_world().rig, c);
  for (const LogRecord& r : records) loc.process(r);
  loc.finish();
  const LocalizerStats& s = loc.stats();
  ASSERT_GT(s.lidar_updates, 5U);
  EXPECT_EQ(s.particles_min, 700U);
  EXPECT_EQ(s.particles_max, 700U);
  EXPECT_EQ(s.particles_sum, 700U * s.lidar_updates);
  EXPECT_DOUBLE_EQ(s.particles_mean(), 700.0);
}

TEST(Localizer, RestartsGloballyWhenEveryParticleHasWeightZero) {
  // docs/localizer.md: every particle outside the building, in unknown cells (free_space_only
  // gives each weight 0 at the first correction), so the filter starts over uniformly in the
  // free space.
  const auto records = simulate_office_route({{1.0, 1.0}, {2.0, 1.0}}, 0.0);
  LocalizerConfig c;
  c.method = Method::kMcl;
  c.particles = 2000;
  c.initial_pose = InitialPose{{3.05, -0.25, 0.0}, {0.005, 0.005, 0.01}};
  Localizer loc(office_world().map, 0, office_world().rig, c);
  for (size_t i = 0; i < loc.particles().size(); ++i) ASSERT_FALSE(in_free_cell(loc.particles(), i)) << i;
  bool checked = false;
  loc.on_update = [&](const FilterUpdate&) {
    if (checked) return;
    checked = true;
    EXPECT_EQ(loc.stats().reinitializations, 1U);
    const ParticleSet& p = loc.particles();
    ASSERT_EQ(p.size(), 2000U);
    for (size_t i = 0; i < p.size(); ++i) ASSERT_TRUE(in_free_cell(p, i)) << i;
    // Uniform over the 12 m x 8 m floor: a standard deviation near 12/sqrt(12) and 8/sqrt(12)
    // less the walls, and every heading.
    const Pose2 s = spread(p);
    EXPECT_GT(s.x_m, 3.0);
    EXPECT_GT(s.y_m, 2.0);
    EXPECT_GT(s.yaw_rad, 1.5);
  };
  for (const LogRecord& r : records) loc.process(r);
  loc.finish();
  EXPECT_TRUE(checked);
  // Once restarted, particles in the free space always have a weight: no second restart.
  EXPECT_EQ(loc.stats().reinitializations, 1U);
  EXPECT_GT(loc.stats().lidar_updates, 3U);
}

TEST(Localizer, NoRestartWhileSomeParticleHasAWeight) {
  const auto records = simulate_office_route({{1.0, 1.0}, {2.0, 1.0}}, 0.0);
  LocalizerConfig c;
  c.method = Method::kMcl;
  c.particles = 500;
  c.initial_pose = InitialPose{{1.0, 1.0, 0.0}, {0.1, 0.1, 0.05}};
  Localizer loc(office_world().map, 0, office_world().rig, c);
  for (const LogRecord& r : records) loc.process(r);
  loc.finish();
  EXPECT_GT(loc.stats().lidar_updates, 3U);
  EXPECT_EQ(loc.stats().reinitializations, 0U);
}

// The particles after odometry only (no correction: nothing but motion noise spreads them),
// from one pose, along the same drive and turn recorded at `hz`.
Pose2 spread_after_odometry(double hz, uint64_t seed) {
  LocalizerConfig c;
  c.method = Method::kMcl;
  c.particles = 6000;
  c.seed = seed;
  c.initial_pose = InitialPose{{1.0, 1.0, 0.0}, {1e-9, 1e-9, 1e-9}};
  Localizer loc(office_world().map, 0, office_world().rig, c);
  // 0.12 m/s and 0.11 rad/s: every odometry step, even at 10 Hz, is well below a noise chunk
  // (d_xy = 0.1 m, d_theta = 0.03 rad), so the chunks are the same size at every rate.
  const auto traj = test::route_trajectory({{1.0, 1.0}, {4.0, 1.0}, {4.0, 1.5}}, 0.0, 0.12, 0.11, hz);
  for (size_t i = 0; i < traj.size(); ++i) {
    loc.process(OdomRecord{static_cast<double>(i) / hz, between(traj[0], traj[i])});
  }
  return spread(loc.particles());
}

TEST(Localizer, MotionNoiseDoesNotDependOnTheOdometryRate) {
  // docs/localizer.md: noise per d_xy / d_theta chunk, not per odometry record. Drawn per
  // record, the cloud would spread with the rate: along the drive, 1.6 times as wide as per
  // chunk at 10 Hz and 3.5 times at 50 Hz (mostly the noise floor's one draw per record).
  // Independent seeds: the sample standard deviations of 6000 particles differ by about 1.3 %
  // between two runs; the chunks differ by up to 7 % in size (9, 17 and 42 steps of odometry).
  const Pose2 at20 = spread_after_odometry(20.0, 2);
  EXPECT_GT(at20.x_m, 0.03);  // the noise is there at all
  for (const auto& [hz, seed] : {std::pair{10.0, 1U}, std::pair{50.0, 3U}}) {
    const Pose2 s = spread_after_odometry(hz, seed);
    EXPECT_NEAR(s.x_m / at20.x_m, 1.0, 0.1) << hz << " Hz";
    EXPECT_NEAR(s.y_m / at20.y_m, 1.0, 0.1) << hz << " Hz";
    EXPECT_NEAR(s.yaw_rad / at20.yaw_rad, 1.0, 0.1) << hz << " Hz";
  }
}

}  // namespace
}  // namespace floorcue
