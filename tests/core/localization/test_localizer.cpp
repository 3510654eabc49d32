#include "core/localization/localizer.hpp"
#include "core/localization/room_classifier.hpp"
#include "tests/core/localization/synthetic_world.hpp"
#include "tests/support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <string>

namespace floorcue {
namespace {

using test::kPi;
using test::office_world;
using test::simulate_office_route;

struct Replay {
  std::vector<std::pair<double, Pose2>> estimates;
  std::map<double, Pose2> truth;
  const Localizer* localizer = nullptr;
};

Replay run(Localizer& loc, const std::vector<LogRecord>& records) {
  Replay r;
  r.localizer = &loc;
  loc.on_update = [&](const FilterUpdate& u) { r.estimates.emplace_back(u.t_s, loc.estimate().pose); };
  for (const LogRecord& rec : records) {
    if (const auto* gt = std::get_if<GroundTruthRecord>(&rec)) r.truth[gt->t_s] = gt->pose;
    loc.process(rec);
  }
  loc.finish();
  return r;
}

double position_error(const Replay& r, size_t i) {
  const auto& [t, p] = r.estimates[i];
  const Pose2& gt = r.truth.lower_bound(t - 1e-9)->second;
  return std::hypot(p.x_m - gt.x_m, p.y_m - gt.y_m);
}

double yaw_error(const Replay& r, size_t i) {
  const auto& [t, p] = r.estimates[i];
  return std::abs(wrap_angle(p.yaw_rad - r.truth.lower_bound(t - 1e-9)->second.yaw_rad));
}

LocalizerConfig config(Method m, size_t particles) {
  LocalizerConfig c;
  c.method = m;
  c.particles = particles;
  c.seed = 3;
  return c;
}

// Corridor west -> office A -> back -> office B: rooms A and B have the same geometry.
const std::vector<Point2> kTour = {{1.0, 1.0}, {2.0, 1.0}, {2.0, 4.0}, {2.0, 1.0}, {6.0, 1.0}, {6.0, 4.5}};

TEST(Localizer, TrackingFromTheTruthStaysClose) {
  const auto records = simulate_office_route(kTour, 0.0);
  LocalizerConfig c = config(Method::kMcl, 2000);
  c.initial_pose = InitialPose{{1.0, 1.0, 0.0}, {0.1, 0.1, 0.05}};
  Localizer loc(office_world().map, 0, office_world().rig, c);
  const Replay r = run(loc, records);
  ASSERT_GT(r.estimates.size(), 50U);
  for (size_t i = 0; i < r.estimates.size(); ++i) {
    ASSERT_LT(position_error(r, i), 0.2) << "t = " << r.estimates[i].first;
    ASSERT_LT(yaw_error(r, i), 0.1) << "t = " << r.estimates[i].first;
  }
  EXPECT_TRUE(loc.estimate().converged);
  EXPECT_EQ(loc.stats().initialization, "tracking");
}

TEST(Localizer, SemanticCuesTellIdenticalRoomsApart) {
  // Start in office B facing its desk: the floor plan alone cannot say A or B.
  const auto records = simulate_office_route({{6.0, 4.0}, {6.0, 5.5}, {5.0, 5.5}, {5.0, 3.5}}, kPi / 2);
  Localizer loc(office_world().map, 0, office_world().rig, config(Method::kSmcl, 5000),
                &office_world().visibility);
  const Replay r = run(loc, records);
  ASSERT_FALSE(r.estimates.empty());
  EXPECT_LT(position_error(r, r.estimates.size() - 1), 0.3);
  EXPECT_LT(yaw_error(r, r.estimates.size() - 1), 0.2);
  EXPECT_GT(loc.stats().semantic_updates, 10U);
}

TEST(Localizer, SameOutputOnAnyThreadCount) {
  const auto records = simulate_office_route({{6.0, 4.0}, {6.0, 5.5}, {5.0, 5.5}}, kPi / 2);
  std::vector<Replay> runs;
  std::vector<ParticleSet> finals;
  for (int threads : {1, 2, 3}) {
    LocalizerConfig c = config(Method::kSmcl, 3000);  // 3 blocks of particles, unevenly shared
    c.threads = threads;
    Localizer loc(office_world().map, 0, office_world().rig, c, &office_world().visibility);
    runs.push_back(run(loc, records));
    finals.push_back(loc.particles());
  }
  ASSERT_GT(runs[0].estimates.size(), 20U);
  for (size_t k = 1; k < runs.size(); ++k) {
    ASSERT_EQ(runs[k].estimates, runs[0].estimates) << "threads differ";
    EXPECT_EQ(finals[k].x_m, finals[0].x_m);
    EXPECT_EQ(finals[k].weight, finals[0].weight);
  }
}

TEST(Localizer, WeightsAccumulateBetweenResamplings) {
  LocalizerConfig c = config(Method::kSmcl, 300);
  c.resampling.min_effective_fraction = 0.0;  // never resample
  c.recovery.mode = RecoveryMode::kNone;
  c.semantic.gate_on_motion = false;  // two frames of a standing robot: both count here
  c.initial_pose = InitialPose{{2.0, 4.0, 0.0}, {0.5, 0.5, 0.5}};
  Localizer loc(office_world().map, 0, office_world().rig, c, &office_world().visibility);
  const ParticleSet before = loc.particles();
  const Detection desk{"desk", 0.9, {200, 0, 260, 1}};
  const Detection board{"whiteboard", 0.9, {300, 0, 340, 1}};
  loc.process(DetectionsRecord{1.0, 0, {desk}});
  loc.process(DetectionsRecord{2.0, 0, {board}});
  loc.finish();
  ASSERT_EQ(loc.stats().semantic_updates, 2U);
  // Expected: w_i proportional to p(z1 | x_i) p(z2 | x_i) (the reference kept only p(z2 | x_i)).
  const SemanticModel model(office_world().visibility, office_world().map.levels[0].floor_plan.grid,
                            c.semantic.model);
  const CameraInfo& cam = office_world().rig.cameras[0];
  const SemanticCue c1{office_world().map.class_index("desk"), detection_cone(cam, desk).center_rad()};
  const SemanticCue c2{office_world().map.class_index("whiteboard"), detection_cone(cam, board).center_rad()};
  std::vector<double> expected(before.size());
  double sum = 0.0;
  for (size_t i = 0; i < before.size(); ++i) {
    const Eigen::Vector2i cell =
        office_world().map.levels[0].floor_plan.grid.world_to_cell({before.x_m[i], before.y_m[i]});
    const bool free = office_world().map.levels[0].floor_plan.grid.is_free(cell.x(), cell.y());
    expected[i] =
        free ? model.likelihood(before.pose(i), {c1}) * model.likelihood(before.pose(i), {c2}) : 0.0;
    sum += expected[i];
  }
  for (size_t i = 0; i < before.size(); ++i) ASSERT_NEAR(loc.particles().weight[i], expected[i] / sum, 1e-12);
}

TEST(Localizer, ASemanticFrameCountsOnlyAfterTheRobotMoved) {
  // Gated like the LiDAR update: a standing robot's cameras see one view many times over.
  const Detection desk{"desk", 0.9, {200, 0, 260, 1}};
  LocalizerConfig c = config(Method::kSmcl, 300);
  c.initial_pose = InitialPose{{2.0, 4.0, 0.0}, {0.5, 0.5, 0.5}};
  Localizer loc(office_world().map, 0, office_world().rig, c, &office_world().visibility);
  loc.process(OdomRecord{0.5, {0.0, 0.0, 0.0}});
  loc.process(DetectionsRecord{1.0, 0, {desk}});
  loc.process(DetectionsRecord{2.0, 0, {desk}});  // not moved: dropped
  loc.process(OdomRecord{2.5, {0.05, 0.0, 0.0}});
  loc.process(DetectionsRecord{3.0, 0, {desk}});  // 5 cm: still dropped
  loc.process(OdomRecord{3.5, {0.15, 0.0, 0.0}});
  loc.process(DetectionsRecord{4.0, 0, {desk}});  // 15 cm since the last update: used
  loc.finish();
  EXPECT_EQ(loc.stats().semantic_updates, 2U);
  EXPECT_EQ(loc.stats().detection_frames, 4U);
}

RoomClassifier classifier_for(const std::string& category) {
  RoomClassifier c;
  c.k = 1;
  for (const ObjectClass& oc : office_world().map.classes) c.classes.push_back(oc.name);
  c.categories = {"office", "kitchen", "reception"};
  RoomClassifier::Sample s;
  s.category =
      static_cast<int>(std::find(c.categories.begin(), c.categories.end(), category) - c.categories.begin());
  s.counts.assign(c.classes.size(), 0.0F);
  s.counts[static_cast<size_t>(office_world().map.class_index("sink"))] = 1;
  c.samples = {s};
  return c;
}

TEST(Localizer, HierarchicalInitialisationUsesOnlyRoomsOfTheInferredCategory) {
  const auto records =
      simulate_office_route({{10.0, 6.0}, {10.5, 6.5}}, kPi / 2);  // in the kitchen, sink in view
  const RoomClassifier rooms = classifier_for("kitchen");
  LocalizerConfig c = config(Method::kHmcl, 2000);
  c.rooms.frames = 3;
  c.rooms.uniform_fraction = 0.0;  // all in the kitchen; the mixture is the next test's
  Localizer loc(office_world().map, 0, office_world().rig, c, nullptr, &rooms);
  bool checked = false;
  loc.on_update = [&](const FilterUpdate&) {
    if (checked) return;
    checked = true;
    const ParticleSet& p = loc.particles();
    for (size_t i = 0; i < p.size(); ++i) {
      ASSERT_GT(p.x_m[i], 7.9);
      ASSERT_GT(p.y_m[i], 1.9);
    }
  };
  for (const LogRecord& r : records) loc.process(r);
  EXPECT_TRUE(checked);
  EXPECT_NE(loc.stats().initialization.find("kitchen"), std::string::npos) << loc.stats().initialization;
}

TEST(Localizer, HierarchicalInitialisationKeepsAUniformShare) {
  // Never bet everything on one category: 10 % of the particles anywhere in the free space.
  const auto records = simulate_office_route({{10.0, 6.0}, {10.5, 6.5}}, kPi / 2);
  const RoomClassifier rooms = classifier_for("kitchen");
  LocalizerConfig c = config(Method::kHmcl, 2000);
  c.rooms.frames = 3;
  Localizer loc(office_world().map, 0, office_world().rig, c, nullptr, &rooms);
  std::optional<size_t> in_kitchen;
  loc.on_update = [&](const FilterUpdate&) {
    if (in_kitchen) return;
    in_kitchen = 0;
    const ParticleSet& p = loc.particles();
    for (size_t i = 0; i < p.size(); ++i) *in_kitchen += p.x_m[i] > 7.9 && p.y_m[i] > 1.9 ? 1 : 0;
  };
  for (const LogRecord& r : records) loc.process(r);
  ASSERT_TRUE(in_kitchen);
  // 1800 drawn in the kitchen, 200 uniform (of which some land in the kitchen too).
  EXPECT_GE(*in_kitchen, 1800U);
  EXPECT_LT(*in_kitchen, 1990U);
  EXPECT_NE(loc.stats().initialization.find("200 particles uniform"), std::string::npos)
      << loc.stats().initialization;
}

TEST(Localizer, FallsBackToUniformWhenTheCategoryHasNoFreeCell) {
  const auto records = simulate_office_route({{10.0, 6.0}, {10.5, 6.5}}, kPi / 2);
  const RoomClassifier rooms = classifier_for("reception");  // confident, but there is none
  LocalizerConfig c = config(Method::kHmcl, 500);
  c.rooms.frames = 2;
  Localizer loc(office_world().map, 0, office_world().rig, c, nullptr, &rooms);
  for (const LogRecord& r : records) loc.process(r);
  EXPECT_TRUE(loc.initialized());
  EXPECT_NE(loc.stats().initialization.find("no free cell"), std::string::npos) << loc.stats().initialization;
}

TEST(Localizer, InitialisesAfterTheWaitWithoutDetections) {
  const RoomClassifier rooms = classifier_for("kitchen");
  LocalizerConfig c = config(Method::kHmcl, 100);
  c.rooms.max_wait_s = 2.0;
  Localizer loc(office_world().map, 0, office_world().rig, c, nullptr, &rooms);
  loc.process(OdomRecord{0.0, {}});
  EXPECT_FALSE(loc.initialized());
  loc.process(OdomRecord{2.5, {}});
  EXPECT_TRUE(loc.initialized());
  EXPECT_NE(loc.stats().initialization.find("no detection frame"), std::string::npos);
}

TEST(Localizer, MissingModelsAreErrors) {
  EXPECT_THROW(Localizer(office_world().map, 0, office_world().rig, config(Method::kSmcl, 10)),
               std::exception);
  EXPECT_THROW(Localizer(office_world().map, 0, office_world().rig, config(Method::kHmcl, 10)),
               std::exception);
  EXPECT_THROW(Localizer(office_world().map, 3, office_world().rig, config(Method::kMcl, 10)),
               std::exception);
}

TEST(Localizer, KidnappedRobotRecovers) {
  // Tracking starts in the corridor, but the robot is in office B: augmented MCL injects
  // particles when the LiDAR likelihood drops, and the semantic cues pick the right room.
  const auto records = simulate_office_route(
      {{6.0, 4.0}, {6.0, 5.5}, {5.0, 5.5}, {5.0, 3.5}, {6.5, 3.5}, {6.5, 5.5}}, kPi / 2);
  // 10,000 particles (the paper's count): with the defaults fitted to real runs (issue 17),
  // 3,000 and 6,000 settle in the congruent office A, 4 m off (seed 3). Recovery is a matter
  // of chance, so over seeds: measured, seeds 1, 3 and 4 end within 1.2 cm of the truth, seed 2
  // in office A (and 5 of the seeds 1-6). Without injection none recovers.
  std::string recovered;
  for (uint64_t seed = 1; seed <= 4; ++seed) {
    LocalizerConfig c = config(Method::kSmcl, 10000);
    c.seed = seed;
    c.initial_pose = InitialPose{{10.0, 1.0, 0.0}, {0.1, 0.1, 0.05}};
    Localizer loc(office_world().map, 0, office_world().rig, c, &office_world().visibility);
    const Replay r = run(loc, records);
    EXPECT_GT(loc.stats().injected_particles, 0U) << "seed " << seed;
    recovered += position_error(r, r.estimates.size() - 1) < 0.3 ? "+" : "-";
  }
  EXPECT_EQ(std::count(recovered.begin(), recovered.end(), '+'), 3) << recovered;
}

}  // namespace
}  // namespace floorcue
