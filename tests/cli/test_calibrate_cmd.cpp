// floorcue calibrate, end to end (issue 26): what it prints, writes and exits with when the
// calibrated values track better, and when nothing does.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/common/json_text.hpp"
#include "core/eval/calibration.hpp"
#include "core/localization/localizer_config.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

namespace fs = std::filesystem;
using test::run_floorcue;
using test::shell_quote;

fs::path carmen(const std::string& run) { return test::shared_data_dir() / "carmen" / run; }

// csail: the calibrated motion and sigma both track better than the defaults, so both are
// written, and calibrate exits 0 with the search and the four checks printed.
TEST(CalibrateCmd, WritesTheCalibratedValuesWhereTheyTrackBetter) {
  FLOORCUE_REQUIRE_SHARED_DATA("carmen");
  test::TempDir tmp;
  const auto r = run_floorcue("calibrate -q " + shell_quote(carmen("csail") / "map.yaml") + " " +
                              shell_quote(carmen("csail") / "log.jsonl.gz") + " -o " +
                              shell_quote(tmp / "localizer.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("chosen by tracking the second halves"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("<- chosen"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("kept:"), std::string::npos) << r.out;
  const LocalizerConfig written = load_localizer_config(tmp / "localizer.json");
  EXPECT_LT(written.lidar.beam_end.sigma_obs_m, LocalizerConfig{}.lidar.beam_end.sigma_obs_m);
  EXPECT_NE(written.motion.omni.alpha1, LocalizerConfig{}.motion.omni.alpha1);
}

// fhw's first half (a museum full of people): no calibrated value tracks it better than the
// defaults by more than 1 mm. calibrate keeps the defaults, says which and by how much, writes
// them (so a pipeline has a config) and exits 1.
TEST(CalibrateCmd, KeepsTheBaseAndExitsOneWhenNothingTracksBetter) {
  FLOORCUE_REQUIRE_SHARED_DATA("carmen");
  test::TempDir tmp;
  const fs::path log = carmen("fhw") / "log.jsonl.gz";
  split_at_middle(log, tmp / "first.jsonl", tmp / "second.jsonl");
  const auto r = run_floorcue("calibrate -q " + shell_quote(carmen("fhw") / "map.yaml") + " " +
                              shell_quote(tmp / "first.jsonl") + " -o " + shell_quote(tmp / "localizer.json"));
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("kept:      the default motion noise"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("kept:      the default sigma_obs_m"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("nothing could be improved"), std::string::npos) << r.err;
  EXPECT_EQ(test::read_text(tmp / "localizer.json"), dump_canonical(to_json(LocalizerConfig{})));
}

TEST(CalibrateCmd, ALogWithoutGroundTruthIsAClearError) {
  test::TempDir tmp;
  // The spec's example log without its ground-truth record.
  std::string log = test::read_text(test::source_dir() / "tests/data/log/spec-example/log.jsonl");
  log.erase(log.find("{\"type\":\"ground_truth\""));
  test::write_text(tmp / "log.jsonl", log);
  const fs::path map = test::source_dir() / "maps/demo-office/demo-office.floorcue.json";
  const auto r = run_floorcue("calibrate " + shell_quote(map) + " " + shell_quote(tmp / "log.jsonl") + " -o " +
                              shell_quote(tmp / "localizer.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("log.jsonl"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no ground-truth records"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "localizer.json"));
}

}  // namespace
}  // namespace floorcue
