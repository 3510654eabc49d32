// The localizer on real data: 11 dual-LiDAR frames of a stationary Kuka YouBot with its
// OptiTrack ground truth, in the gmapping map they were taken in (../shared/data/hsmcl-youbot,
// from PRBonn/hsmcl). Skipped when the data is absent.

#include <gtest/gtest.h>

#include <cmath>

#include "core/localization/beam_end_model.hpp"
#include "core/localization/localization_map.hpp"
#include "core/localization/localizer.hpp"
#include "core/log/log_reader.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

using test::kPi;

struct YouBot {
  SemanticMap map;
  LogHeader header;
  std::vector<LogRecord> records;
  MergedScan first_scan;
  Pose2 truth;
};

YouBot load() {
  const auto dir = test::shared_data_dir() / "hsmcl-youbot";
  YouBot y;
  y.map = semantic_map_from_map_server(dir / "YouBotMap.yaml");
  LogReader reader(dir / "youbot-11-frames.jsonl");
  y.header = reader.header();
  ScanAssembler assembler(y.header);
  bool have_scan = false, have_truth = false;
  while (auto r = reader.next()) {
    if (const auto* s = std::get_if<ScanRecord>(&*r); s && !have_scan) {
      for (MergedScan& m : assembler.add(*s)) {
        y.first_scan = std::move(m);
        have_scan = true;
      }
    }
    if (const auto* g = std::get_if<GroundTruthRecord>(&*r); g && !have_truth) {
      y.truth = g->pose;
      have_truth = true;
    }
    y.records.push_back(std::move(*r));
  }
  EXPECT_TRUE(have_scan && have_truth);
  return y;
}

TEST(YouBotData, BeamEndLikelihoodPeaksAtTheGroundTruth) {
  FLOORCUE_REQUIRE_SHARED_DATA("hsmcl-youbot");
  const YouBot y = load();
  ASSERT_GT(y.first_scan.ends.size(), 1500U);  // both lidars merged, invalid beams dropped
  const BeamEndModel model(y.map.levels[0].floor_plan.grid, {});
  const BeamEnds ends = subsample_beams(y.first_scan.ends, 100);
  const double at_truth = model.likelihood(y.truth, ends);
  for (int k = 0; k < 8; ++k) {
    const double a = k * kPi / 4;
    const Pose2 off{y.truth.x_m + 0.5 * std::cos(a), y.truth.y_m + 0.5 * std::sin(a), y.truth.yaw_rad};
    EXPECT_GT(at_truth, model.likelihood(off, ends)) << "0.5 m towards " << a << " rad";
  }
  const Pose2 turned{y.truth.x_m, y.truth.y_m, wrap_angle(y.truth.yaw_rad + kPi)};
  EXPECT_GT(at_truth, model.likelihood(turned, ends));
  // Also with every beam.
  EXPECT_GT(at_truth, model.likelihood(turned, y.first_scan.ends));
}

TEST(YouBotData, TrackingFromAnOffsetPriorConvergesOnTheGroundTruth) {
  // The robot stands still, so only the LiDAR can pull the cloud from a prior 0.3 m and
  // 0.15 rad off the truth (std 0.3) onto it.
  FLOORCUE_REQUIRE_SHARED_DATA("hsmcl-youbot");
  const YouBot y = load();
  LocalizerConfig c;
  c.method = Method::kMcl;
  c.particles = 2000;
  c.seed = 1;
  const Pose2 prior{y.truth.x_m + 0.3, y.truth.y_m, y.truth.yaw_rad - 0.15};
  c.initial_pose = InitialPose{prior, {0.3, 0.3, 0.3}};
  c.update.min_distance_m = 0.0;  // without Table II's gate every one of the 11 frames weighs
  Localizer loc(y.map, 0, y.header, c);
  const PoseEstimate start = loc.estimate();
  EXPECT_GT(std::hypot(start.pose.x_m - y.truth.x_m, start.pose.y_m - y.truth.y_m), 0.25);
  size_t updates = 0;
  loc.on_update = [&](const FilterUpdate&) { ++updates; };
  for (const LogRecord& r : y.records) loc.process(r);
  loc.finish();
  EXPECT_EQ(updates, 11U);
  const PoseEstimate& e = loc.estimate();
  EXPECT_LT(std::hypot(e.pose.x_m - y.truth.x_m, e.pose.y_m - y.truth.y_m), 0.1);
  EXPECT_LT(std::abs(wrap_angle(e.pose.yaw_rad - y.truth.yaw_rad)), 0.1);
  // The cloud ends narrower than the prior it started from.
  EXPECT_LT(e.xy_std_m, 0.3);
  EXPECT_LT(e.yaw_std_rad, 0.3);
  EXPECT_LT(e.xy_std_m, start.xy_std_m);
  EXPECT_LT(e.yaw_std_rad, start.yaw_std_rad);
}

TEST(YouBotData, TableTwosGateLetsOnlyTheFirstScanOfAStandingRobotThrough) {
  FLOORCUE_REQUIRE_SHARED_DATA("hsmcl-youbot");
  const YouBot y = load();
  LocalizerConfig c;
  c.method = Method::kMcl;
  c.particles = 500;
  c.initial_pose = InitialPose{y.truth, {0.2, 0.2, 0.1}};
  Localizer loc(y.map, 0, y.header, c);
  for (const LogRecord& r : y.records) loc.process(r);
  loc.finish();
  EXPECT_EQ(loc.stats().merged_scans, 11U);
  EXPECT_EQ(loc.stats().lidar_updates, 1U);
}

}  // namespace
}  // namespace floorcue
