// tmcl's re-seeding (sign_reseeding.hpp) on maps/demo-office's door signs.
#include "core/localization/sign_reseeding.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.hpp"
#include "core/localization/localizer.hpp"
#include "core/map/native_format.hpp"
#include "core/sim/simulator.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

SemanticMap demo() { return load_semantic_map(test::source_dir() / "maps/demo-office/demo-office.floorcue.json"); }

LogHeader two_cameras() {
  LogHeader h;
  h.cameras = {{"front", 640, 480, 615.0, 615.0, 320.0, 240.0, {0, 0, 0}},
               {"left", 640, 480, 615.0, 615.0, 320.0, 240.0, {0, 0, 1.5707963267948966}}};
  return h;
}

// 1000 particles in Office 101, equally weighted but for the first 500 (heavier).
ParticleSet cloud() {
  ParticleSet p;
  p.resize(1000);
  for (size_t i = 0; i < 1000; ++i) {
    p.set_pose(i, {1.0 + 0.002 * static_cast<double>(i), 10.0, 0.0});
    p.weight[i] = i < 500 ? 1.5e-3 : 0.5e-3;
  }
  return p;
}

TextRecord read(int camera, const std::string& text, double bearing, double confidence = 0.9) {
  return {1.0, camera, {{text, confidence, std::nullopt, bearing}}};
}

TEST(SignReseeding, AMatchMovesTheWeakestParticlesToWhereTheSignIsReadFacingIt) {
  const SemanticMap map = demo();
  const Level& level = map.levels[0];
  const Sign& sign = *std::find_if(level.signs.begin(), level.signs.end(),
                                   [&](const Sign& s) { return level.sign_text(s) == "Office 103"; });
  const std::vector<size_t> readable = readable_cells(level.floor_plan.grid, sign, {});
  SignReseeder reseeder(level, two_cameras(), {});
  ParticleSet p = cloud();
  Rng rng(1);
  size_t in_corridor = 0;
  EXPECT_EQ(reseeder.apply(read(1, "Office 103", 0.2), p, rng), 200U);  // injection ratio 0.2
  double sum = 0.0;
  size_t moved = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    sum += p.weight[i];
    const Point2 at(p.x_m[i], p.y_m[i]);
    if (i < 500) {  // the heavier half stays
      EXPECT_EQ(at, Point2(1.0 + 0.002 * static_cast<double>(i), 10.0));
      continue;
    }
    if (at.y() == 10.0) continue;
    ++moved;
    // Where the sign can be read from: the corridor, and through the doors opposite, the
    // rooms across it (never Office 103 itself, y above 7.45 m).
    const Eigen::Vector2i cell = level.floor_plan.grid.world_to_cell(at);
    EXPECT_TRUE(std::binary_search(readable.begin(), readable.end(), level.floor_plan.grid.index(cell.x(), cell.y())))
        << at.transpose();
    EXPECT_LT(at.y(), 7.3);
    in_corridor += at.y() > 5.3 ? 1 : 0;
    const Point2 d = sign.position - at;
    const double seen = wrap_angle(std::atan2(d.y(), d.x()) - (p.yaw_rad[i] + 1.5707963267948966));
    EXPECT_NEAR(seen, 0.2, 0.45);  // 4.5 sigma of the 0.1 rad heading noise
  }
  EXPECT_EQ(moved, 200U);
  EXPECT_GT(in_corridor, 120U);  // most of the readable floor is the corridor's
  EXPECT_NEAR(sum, 1.0, 1e-12);
}

TEST(SignReseeding, OnlyANewCameraAndMatchPairReseeds) {
  const SemanticMap map = demo();
  SignReseeder reseeder(map.levels[0], two_cameras(), {});
  ParticleSet p = cloud();
  Rng rng(2);
  EXPECT_EQ(reseeder.apply(read(0, "Kitchen", 0.0), p, rng), 200U);
  EXPECT_EQ(reseeder.apply(read(0, "Kitchen", 0.1), p, rng), 0U);  // the same pair again
  EXPECT_EQ(reseeder.apply(read(1, "Kitchen", 0.1), p, rng), 200U);  // another camera
  EXPECT_EQ(reseeder.apply(read(1, "Kitchen", 0.1, 0.3), p, rng), 0U);  // below min_confidence
}

TEST(SignReseeding, MatchesAreThePaperCodesSubstringRule) {
  const SemanticMap map = demo();
  SignReseeder reseeder(map.levels[0], two_cameras(), {});
  ParticleSet p = cloud();
  Rng rng(3);
  EXPECT_EQ(reseeder.apply(read(0, "Office 10", 0.0), p, rng), 0U);    // partial: no name in it
  EXPECT_EQ(reseeder.apply(read(0, "Office 1O3", 0.0), p, rng), 0U);   // a confusion: no match
  EXPECT_EQ(reseeder.apply(read(0, "-> Office 103", 0.0), p, rng), 200U);  // the name inside it
}

// A simulated run through the demo office, seed 2 (signs read with the default errors).
std::pair<LogHeader, std::vector<LogRecord>> simulate_demo(const SemanticMap& map, double duration_s) {
  sim::SimulationConfig sc;
  sc.seed = 2;
  sc.duration_s = duration_s;
  std::pair<LogHeader, std::vector<LogRecord>> out;
  (void)sim::simulate(
      map, sc, [&](const LogHeader& h) { out.first = h; }, [&](const LogRecord& r) { out.second.push_back(r); });
  return out;
}

// End to end: a simulated run through the demo office (signs read with the default errors).
// tmcl finds the robot where LiDAR alone (mcl) sees eight congruent rooms.
TEST(SignReseeding, TmclLocalizesASimulatedRunThatMclCannot) {
  const SemanticMap map = demo();
  const auto run = simulate_demo(map, 90.0);
  const LogHeader& header = run.first;
  const std::vector<LogRecord>& records = run.second;
  size_t reads = 0;
  for (const LogRecord& r : records) {
    if (const auto* t = std::get_if<TextRecord>(&r)) reads += t->reads.size();
  }
  ASSERT_GT(reads, 10U);
  const auto final_error = [&](Method m) {
    LocalizerConfig c;
    c.method = m;
    c.particles = 3000;
    c.seed = 1;
    Localizer loc(map, 0, header, c);
    Pose2 truth;
    for (const LogRecord& r : records) {
      if (const auto* g = std::get_if<GroundTruthRecord>(&r)) truth = g->pose;
      loc.process(r);
    }
    loc.finish();
    if (m == Method::kTmcl) {
      EXPECT_GT(loc.stats().text_reseeded_particles, 0U);
    }
    return std::hypot(loc.estimate().pose.x_m - truth.x_m, loc.estimate().pose.y_m - truth.y_m);
  };
  EXPECT_LT(final_error(Method::kTmcl), 0.5);
  EXPECT_GT(final_error(Method::kMcl), 2.0) << "mcl found the robot: the run no longer needs the signs";
}

// Beating the code: a belief that already explains a read keeps its particles. Tracking from
// the true pose, tmcl re-seeds for the reads its cloud cannot explain only; the paper's rule
// (explained_weight -1) re-seeds at every new (camera, match) pair.
TEST(SignReseeding, TmclLeavesABeliefThatExplainsTheReadAlone) {
  const SemanticMap map = demo();
  const auto run = simulate_demo(map, 60.0);
  const LogHeader& header = run.first;
  const std::vector<LogRecord>& records = run.second;
  const auto first_truth =
      std::get_if<GroundTruthRecord>(&*std::find_if(records.begin(), records.end(), [](const LogRecord& r) {
        return std::holds_alternative<GroundTruthRecord>(r);
      }));
  ASSERT_NE(first_truth, nullptr);
  const auto reseeded = [&](double explained_weight) {
    LocalizerConfig c;
    c.method = Method::kTmcl;
    c.particles = 2000;
    c.text.explained_weight = explained_weight;
    c.initial_pose = InitialPose{first_truth->pose, {0.1, 0.1, 0.05}};
    Localizer loc(map, 0, header, c);
    for (const LogRecord& r : records) loc.process(r);
    loc.finish();
    return loc.stats().text_reseeded_particles;
  };
  const size_t paper = reseeded(-1.0);
  ASSERT_GT(paper, 0U);
  EXPECT_LT(reseeded(0.5), paper / 2);
}

TEST(SignReseeding, TmclOnAMapWithoutSignsSaysWhatToDo) {
  SemanticMap map = demo();
  map.levels[0].signs.clear();
  LocalizerConfig c;
  c.method = Method::kTmcl;
  try {
    Localizer loc(map, 0, two_cameras(), c);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("floorcue signs place"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace floorcue
