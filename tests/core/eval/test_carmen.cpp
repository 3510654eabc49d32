// Issue 17: the localizer on logs floorcue did not make. Five real robot runs (../shared/data/
// carmen: raw wheel odometry, real LiDAR, SLAM ground truth), tracked from the first
// ground-truth pose with the default configuration, must succeed (lost at most 1 % of the
// time, Sec. IV-B) with ATE <= 0.12 m. Issue 26: calibrating (on the whole run, or on its first
// half for the second) must never track worse than the defaults.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/json_text.hpp"
#include "core/eval/calibration.hpp"
#include "core/eval/log_truth.hpp"
#include "core/eval/metrics.hpp"
#include "core/eval/runner.hpp"
#include "core/localization/localization_map.hpp"
#include "core/localization/localizer.hpp"
#include "core/log/log_reader.hpp"
#include "core/log/tum_trajectory.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

const char* const kRuns[] = {"csail", "freiburg-101", "fhw", "edmonton", "belgioioso"};

std::filesystem::path run_dir(const std::string& run) { return test::shared_data_dir() / "carmen" / run; }

// Tracking as floorcue calibrate and the table of docs/localizer.md do it: mcl from the first
// ground-truth pose (std 0.2 m, 0.2 m, 0.1 rad), 2000 particles, seed 1.
TrackingScore track(const SemanticMap& map, const std::filesystem::path& map_path, const std::filesystem::path& log,
                    const LocalizerConfig& config) {
  TrackingSettings t;
  t.threads = 1;
  return track_logs(map, map_path, {log}, config, t);
}

class CarmenRun : public ::testing::TestWithParam<const char*> {};

TEST_P(CarmenRun, TracksWithTheDefaultConfiguration) {
  FLOORCUE_REQUIRE_SHARED_DATA("carmen");
  const std::filesystem::path dir = run_dir(GetParam());
  const SemanticMap map = semantic_map_from_map_server(dir / "map.yaml");
  const TrackingScore run = track(map, dir / "map.yaml", dir / "log.jsonl.gz", LocalizerConfig{});
  ASSERT_TRUE(std::isfinite(run.ate_m)) << GetParam() << " never converged";
  EXPECT_EQ(run.success, 1) << GetParam() << ": lost " << 100 * run.lost << " % of the time";
  EXPECT_LE(run.ate_m, 0.12) << GetParam();
}

// Issue 26: calibrating never makes tracking worse. On fhw the maximum-likelihood config of
// the old calibrate tracked at 0.341 m where the defaults track at 0.082 m. The config that
// `floorcue calibrate` writes (here: read back from its JSON), calibrated on the whole run,
// tracks that run with an ATE within 5 mm of the defaults' or better, and succeeds where they do.
TEST_P(CarmenRun, CalibratedOnTheWholeRunNeverTracksWorse) {
  FLOORCUE_REQUIRE_SHARED_DATA("carmen");
  const std::filesystem::path dir = run_dir(GetParam());
  const SemanticMap map = semantic_map_from_map_server(dir / "map.yaml");
  test::TempDir tmp;
  TrackingSettings t;
  const CalibrationReport report =
      calibrate_by_tracking(map, dir / "map.yaml", {dir / "log.jsonl.gz"}, LocalizerConfig{}, t, tmp / "scratch");
  const LocalizerConfig written = parse_localizer_config(dump_canonical(to_json(report.config)), "localizer.json");
  const TrackingScore defaults = track(map, dir / "map.yaml", dir / "log.jsonl.gz", LocalizerConfig{});
  const TrackingScore calibrated = track(map, dir / "map.yaml", dir / "log.jsonl.gz", written);
  EXPECT_GE(calibrated.success, defaults.success) << GetParam();
  EXPECT_LE(calibrated.ate_m, defaults.ate_m + 0.005) << GetParam();
}

// Calibrated on the first half of a run, the second half tracks as well as with the defaults:
// successful where they are, and an ATE within 5 mm of theirs or better.
TEST_P(CarmenRun, CalibratedOnTheFirstHalfTracksTheSecondAtLeastAsWell) {
  FLOORCUE_REQUIRE_SHARED_DATA("carmen");
  const std::filesystem::path dir = run_dir(GetParam());
  const SemanticMap map = semantic_map_from_map_server(dir / "map.yaml");
  test::TempDir tmp;
  const auto first = tmp / "first.jsonl";
  const auto second = tmp / "second.jsonl";
  split_at_middle(dir / "log.jsonl.gz", first, second);
  const LocalizerConfig defaults;
  TrackingSettings t;
  const CalibrationReport report = calibrate_by_tracking(map, dir / "map.yaml", {first}, defaults, t, tmp / "scratch");
  const TrackingScore with_defaults = track(map, dir / "map.yaml", second, defaults);
  const TrackingScore with_fit = track(map, dir / "map.yaml", second, report.config);
  ASSERT_TRUE(std::isfinite(with_fit.ate_m)) << GetParam() << ": the calibrated filter never converged";
  EXPECT_GE(with_fit.success, with_defaults.success) << GetParam();
  EXPECT_LE(with_fit.ate_m, with_defaults.ate_m + 0.005) << GetParam();
}

// README, Status: "localizes globally on five real robot runs". mcl from a uniform start over
// the whole map (20,000 particles, as carmen_benchmark's global runs), seed 1, on the run's
// first 40 s: the first converged estimate (Sec. IV-B: within 0.3 m and pi/4 of the ground
// truth) comes within 30 s, and the estimate at 40 s is still converged, not a passing match.
TEST_P(CarmenRun, LocalizesGloballyWithinThirtySeconds) {
  FLOORCUE_REQUIRE_SHARED_DATA("carmen");
  const std::filesystem::path dir = run_dir(GetParam());
  const SemanticMap map = semantic_map_from_map_server(dir / "map.yaml");
  const LogTruth truth = read_log_truth(dir / "log.jsonl.gz");
  LocalizerConfig c;
  c.method = Method::kMcl;
  c.particles = 20000;  // as carmen_benchmark's global runs
  c.seed = 1;
  LogReader reader(dir / "log.jsonl.gz");
  Localizer localizer(map, 0, reader.header(), c);
  std::vector<StampedPose> estimates;
  localizer.on_update = [&](const FilterUpdate& u) {
    estimates.push_back({u.t_s, localizer.estimate().pose});
  };
  const TimeSpan first_40_s{truth.span.start_s, truth.span.start_s + 40.0};
  while (const std::optional<LogRecord> r = reader.next()) {
    if (record_time_s(*r) > first_40_s.end_s) break;
    localizer.process(*r);
  }
  const RunMetrics m = evaluate_trajectory(estimates, truth.ground_truth, first_40_s);
  ASSERT_TRUE(m.convergence_s) << GetParam() << " never converged in 40 s";
  EXPECT_LE(*m.convergence_s, 30.0) << GetParam();
  const std::vector<PoseError> errors = pose_errors(estimates, truth.ground_truth);
  ASSERT_FALSE(errors.empty());
  EXPECT_TRUE(errors.back().converged) << GetParam() << ": " << errors.back().translation_m << " m off at "
                                       << errors.back().t_s - first_40_s.start_s << " s";
}

INSTANTIATE_TEST_SUITE_P(Carmen, CarmenRun, ::testing::ValuesIn(kRuns),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                           std::string name = param.param;
                           std::erase(name, '-');
                           return name;
                         });

}  // namespace
}  // namespace floorcue
