// Method amcl end to end: nav2 AMCL's steps in the Localizer, on the synthetic office.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <type_traits>
#include <variant>

#include "core/localization/localizer.hpp"
#include "tests/core/localization/synthetic_world.hpp"

namespace floorcue {
namespace {

using test::office_world;
using test::simulate_office_route;

struct AmclRun {
  std::vector<std::pair<double, Pose2>> estimates;
  std::vector<size_t> injected_at;  // stats().injected_particles after each update
  std::map<double, Pose2> truth;
};

AmclRun amcl_replay(Localizer& loc, const std::vector<LogRecord>& records) {
  AmclRun r;
  loc.on_update = [&](const FilterUpdate& u) {
    r.estimates.emplace_back(u.t_s, loc.estimate().pose);
    r.injected_at.push_back(loc.stats().injected_particles);
  };
  for (const LogRecord& rec : records) {
    if (const auto* gt = std::get_if<GroundTruthRecord>(&rec)) r.truth[gt->t_s] = gt->pose;
    loc.process(rec);
  }
  loc.finish();
  return r;
}

double amcl_position_error(const AmclRun& r, size_t i) {
  const auto& [t, p] = r.estimates[i];
  const Pose2& gt = r.truth.lower_bound(t - 1e-9)->second;
  return std::hypot(p.x_m - gt.x_m, p.y_m - gt.y_m);
}

LocalizerConfig amcl_config(size_t particles) {
  LocalizerConfig c;
  c.method = Method::kAmcl;
  c.particles = particles;
  c.seed = 3;
  return c;
}

TEST(LocalizerAmcl, TracksTheOfficeTourWithNav2sDefaults) {
  // Corridor west -> office A -> back -> office B, from the true start pose.
  const auto records =
      simulate_office_route({{1.0, 1.0}, {2.0, 1.0}, {2.0, 4.0}, {2.0, 1.0}, {6.0, 1.0}, {6.0, 4.5}}, 0.0);
  LocalizerConfig c = amcl_config(3000);
  c.initial_pose = InitialPose{{1.0, 1.0, 0.0}, {0.1, 0.1, 0.05}};
  Localizer loc(office_world().map, 0, office_world().rig, c);
  const AmclRun r = amcl_replay(loc, records);
  ASSERT_GT(r.estimates.size(), 40U);
  // nav2's defaults are loose (alphas of 0.2: 0.45 m of noise per metre; sigma_hit 0.2 m): over
  // seeds 1-8 the worst estimate was 0.12-0.22 m off and the mean 0.07-0.09 m.
  double sum = 0.0;
  for (size_t i = 0; i < r.estimates.size(); ++i) {
    ASSERT_LT(amcl_position_error(r, i), 0.3) << "t = " << r.estimates[i].first;
    sum += amcl_position_error(r, i);
  }
  EXPECT_LT(sum / static_cast<double>(r.estimates.size()), 0.12);
  EXPECT_TRUE(loc.estimate().converged);
  const LocalizerStats& s = loc.stats();
  EXPECT_EQ(s.initialization, "tracking");
  // resample_interval 1: a resampling at every filter update; no injection at nav2's defaults.
  EXPECT_EQ(s.resamplings, s.lidar_updates);
  EXPECT_EQ(s.injected_particles, 0U);
  // KLD-sampling with nav2's pf_z: a tracked cloud needs few particles, never below min_particles.
  EXPECT_GE(s.particles_min, 501U);
  EXPECT_LE(s.particles_max, 3000U);
  EXPECT_LT(s.particles_mean(), 1500.0);
  // Filter updates only after 0.25 m along an odom axis or 0.2 rad: the 14.5 m tour and its
  // turns (2 pi in all) give about 60, where mcl's 0.1 m / 0.03 rad give about three times that.
  EXPECT_LT(s.lidar_updates, 100U);
}

TEST(LocalizerAmcl, ItsOwnMaxParticlesIsItsCountWhateverTheRunsParticles) {
  // Table VI in one evaluation: amcl adaptive 1,500-2,500 here, the other methods at --particles.
  const auto records =
      simulate_office_route({{1.0, 1.0}, {2.0, 1.0}, {2.0, 4.0}, {2.0, 1.0}, {6.0, 1.0}}, 0.0);
  LocalizerConfig c = amcl_config(300);
  c.amcl.min_particles = 1500;
  c.amcl.max_particles = 2500;
  c.initial_pose = InitialPose{{1.0, 1.0, 0.0}, {0.1, 0.1, 0.05}};
  Localizer loc(office_world().map, 0, office_world().rig, c);
  EXPECT_EQ(loc.particles().size(), 2500U) << "nav2 starts with max_particles";
  amcl_replay(loc, records);
  EXPECT_GE(loc.stats().particles_min, 1500U);
  EXPECT_LE(loc.stats().particles_max, 2500U);
  EXPECT_GT(loc.stats().resamplings, 0U);

  c.method = Method::kMcl;  // the amcl section is amcl's alone
  const Localizer mcl(office_world().map, 0, office_world().rig, c);
  EXPECT_EQ(mcl.particles().size(), 300U);
}

TEST(LocalizerAmcl, SameOutputOnAnyThreadCount) {
  const auto records = simulate_office_route({{1.0, 1.0}, {2.0, 1.0}, {2.0, 4.0}}, 0.0);
  std::vector<AmclRun> runs;
  std::vector<ParticleSet> finals;
  for (int threads : {1, 3}) {
    LocalizerConfig c = amcl_config(3000);  // 3 blocks of particles while the set is full
    c.threads = threads;
    c.amcl.recovery_alpha_slow = 0.001, c.amcl.recovery_alpha_fast = 0.1;  // injection's draws too
    Localizer loc(office_world().map, 0, office_world().rig, c);
    runs.push_back(amcl_replay(loc, records));
    finals.push_back(loc.particles());
  }
  ASSERT_GT(runs[0].estimates.size(), 10U);
  EXPECT_EQ(runs[1].estimates, runs[0].estimates);
  EXPECT_EQ(runs[1].injected_at, runs[0].injected_at);
  EXPECT_EQ(finals[1].x_m, finals[0].x_m);
}

// A log whose robot is carried from `first`'s end to `second`'s start unseen by odometry.
std::vector<LogRecord> kidnapped_log(const std::vector<Point2>& first, const std::vector<Point2>& second,
                                     double second_yaw, double& kidnap_t_s) {
  std::vector<LogRecord> out = simulate_office_route(first, 0.0);
  Pose2 odom_end;
  for (const LogRecord& r : out) {
    if (const auto* o = std::get_if<OdomRecord>(&r)) odom_end = o->pose, kidnap_t_s = o->t_s;
  }
  kidnap_t_s += 0.05;
  for (LogRecord r : simulate_office_route(second, second_yaw)) {
    std::visit(
        [&](auto& rec) {
          rec.t_s += kidnap_t_s;
          if constexpr (std::is_same_v<std::decay_t<decltype(rec)>, OdomRecord>)
            rec.pose = compose(odom_end, rec.pose);
        },
        r);
    out.push_back(r);
  }
  return out;
}

TEST(LocalizerAmcl, InjectsAfterAKidnapOnlyWhenTheRecoveryAlphasAreSet) {
  double kidnap_t_s = 0.0;
  const auto records = kidnapped_log({{1.0, 1.0}, {4.0, 1.0}}, {{10.0, 4.0}, {10.0, 6.5}, {9.0, 6.5}},
                                     std::numbers::pi / 2, kidnap_t_s);
  for (const bool recovery : {false, true}) {
    LocalizerConfig c = amcl_config(2000);
    c.amcl.min_particles = 2000;  // a constant count: nav2's w_avg scales with 1 / count
    if (recovery) c.amcl.recovery_alpha_slow = 0.001, c.amcl.recovery_alpha_fast = 0.1;
    c.initial_pose = InitialPose{{1.0, 1.0, 0.0}, {0.1, 0.1, 0.05}};
    Localizer loc(office_world().map, 0, office_world().rig, c);
    const AmclRun r = amcl_replay(loc, records);
    if (!recovery) {
      EXPECT_EQ(loc.stats().injected_particles, 0U) << "nav2's defaults inject nothing";
      continue;
    }
    // The first filter update after the kidnap sees the likelihood drop, and its resampling
    // injects (at a share of about 1 - w_fast / w_slow; AmclRecovery's test has the numbers).
    size_t first_after = 0;
    while (r.estimates.at(first_after).first < kidnap_t_s) ++first_after;
    EXPECT_GT(r.injected_at.at(first_after), r.injected_at.at(first_after - 1));
  }
}

}  // namespace
}  // namespace floorcue
