// floorcue evaluate, end to end: scoring a TUM file, and the runner on small logs.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/common/json_text.hpp"
#include "core/common/schema.hpp"
#include "core/log/log_reader.hpp"
#include "core/log/tum_trajectory.hpp"
#include "core/render/png.hpp"
#include "tests/core/eval/eval_test_world.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

namespace fs = std::filesystem;
using test::run_floorcue;
using test::shell_quote;
using test::TempDir;

// The log's ground truth as a TUM trajectory, shifted by `dx_m`.
fs::path truth_as_tum(const fs::path& log, const fs::path& tum, double dx_m) {
  LogReader reader(log);
  std::string text;
  while (auto r = reader.next()) {
    if (const auto* gt = std::get_if<GroundTruthRecord>(&*r)) {
      text += to_tum_line(gt->t_s, {gt->pose.x_m + dx_m, gt->pose.y_m, gt->pose.yaw_rad}) + "\n";
    }
  }
  test::write_text(tum, text);
  return tum;
}

TEST(EvaluateCmd, EstimateEqualToTheGroundTruthSucceedsWithZeroAte) {
  TempDir tmp;
  const fs::path log = test::write_office_log(tmp / "corridor.jsonl", {{1, 1}, {4, 1}});
  const fs::path tum = truth_as_tum(log, tmp / "est.tum", 0.0);
  auto r = run_floorcue("evaluate --estimate " + shell_quote(tum) + " " + shell_quote(log) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = parse_json(r.out, "stdout");
  EXPECT_EQ(j["success"], true);
  EXPECT_EQ(j["convergence_s"], 0.0);
  EXPECT_NEAR(j["ate_m"].get<double>(), 0.0, 1e-5);  // TUM keeps micrometres
  EXPECT_NEAR(j["ate_rad"].get<double>(), 0.0, 1e-6);
  r = run_floorcue("evaluate --estimate " + shell_quote(tum) + " " + shell_quote(log));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("success:         yes"), std::string::npos) << r.out;
}

TEST(EvaluateCmd, EstimateOneMetreOffNeverConvergesButExitsZero) {
  TempDir tmp;
  const fs::path log = test::write_office_log(tmp / "corridor.jsonl", {{1, 1}, {4, 1}});
  const fs::path tum = truth_as_tum(log, tmp / "est.tum", 1.0);
  const auto r = run_floorcue("evaluate --estimate " + shell_quote(tum) + " " + shell_quote(log) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = parse_json(r.out, "stdout");
  EXPECT_EQ(j["success"], false);
  EXPECT_TRUE(j["convergence_s"].is_null());
  EXPECT_TRUE(j["ate_m"].is_null());
  EXPECT_TRUE(j["ate_rad"].is_null());
}

TEST(EvaluateCmd, BadInputIsAClearErrorWithExitTwo) {
  TempDir tmp;
  const fs::path map = test::write_office_map(tmp.path());
  const fs::path log = test::write_office_log(tmp / "corridor.jsonl", {{1, 1}, {2, 1}});
  const fs::path tum = truth_as_tum(log, tmp / "est.tum", 0.0);
  {
    LogWriter w(tmp / "blind.jsonl", test::youbot_rig(91));
    w.write(OdomRecord{0.0, {}});
    w.close();
  }
  auto r = run_floorcue("evaluate --estimate " + shell_quote(tum) + " " + shell_quote(tmp / "blind.jsonl"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no ground-truth records"), std::string::npos) << r.err;
  r = run_floorcue("evaluate --estimate " + shell_quote(tum) + " " + shell_quote(tmp / "missing.jsonl"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.jsonl"), std::string::npos) << r.err;
  r = run_floorcue("evaluate " + shell_quote(map) + " " + shell_quote(tmp / "missing.jsonl") +
                   " --methods mcl -o " + shell_quote(tmp / "rep"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.jsonl"), std::string::npos) << r.err;
  r = run_floorcue("evaluate " + shell_quote(map) + " " + shell_quote(tmp / "blind.jsonl") +
                   " --methods mcl -o " + shell_quote(tmp / "rep"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no ground-truth records"), std::string::npos) << r.err;
  r = run_floorcue("evaluate " + shell_quote(map) + " " + shell_quote(log) + " --methods mcl,ekf -o " +
                   shell_quote(tmp / "rep"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("ekf"), std::string::npos) << r.err;
  r = run_floorcue("evaluate " + shell_quote(map) + " " + shell_quote(log) + " --methods mcl");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("-o REPORT_DIR"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "rep" / "report.json"));
}

TEST(EvaluateCmd, RunsTheLocalizerAndWritesTheSameReportOnAnyThreadCount) {
  TempDir tmp;
  const fs::path map = test::write_office_map(tmp.path());
  const auto logs = test::write_office_logs(tmp.path());
  const std::string args = "evaluate " + shell_quote(map) + " " + shell_quote(logs[0]) + " " +
                           shell_quote(logs[1]) + " --methods mcl,hsmcl --runs 2 --particles 300 --seed 5";
  const auto r1 = run_floorcue(args + " --threads 1 -o " + shell_quote(tmp / "rep1"));
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  const auto r2 = run_floorcue(args + " --threads 2 -o " + shell_quote(tmp / "rep2"));
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  EXPECT_NE(r1.err.find("leave-one-log-out"), std::string::npos) << r1.err;
  EXPECT_NE(r1.out.find("hsmcl"), std::string::npos) << r1.out;
  // The wall-clock times are in timings.json: the report is the same bytes.
  EXPECT_EQ(test::read_text(tmp / "rep1" / "report.json"), test::read_text(tmp / "rep2" / "report.json"));
  EXPECT_EQ(test::read_text(tmp / "rep1" / "report.md"), test::read_text(tmp / "rep2" / "report.md"));
  EXPECT_TRUE(schema_violations(parse_json(test::read_text(tmp / "rep1" / "timings.json"), "timings.json"),
                                "eval-timings.schema.json")
                  .empty());
  for (const char* tum : {"corridor-mcl-0.tum", "corridor-hsmcl-1.tum", "office-a-mcl-1.tum"}) {
    EXPECT_EQ(test::read_text(tmp / "rep1" / "runs" / tum), test::read_text(tmp / "rep2" / "runs" / tum))
        << tum;
  }
  const auto doc = parse_json(test::read_text(tmp / "rep1" / "report.json"), "report.json");
  EXPECT_TRUE(schema_violations(doc, "eval-report.schema.json").empty());
  ASSERT_EQ(doc["runs"].size(), 8U);
  EXPECT_EQ(doc["runs"][1]["seed"], 6);
  EXPECT_EQ(doc["parameters"]["particles"], 300);
  EXPECT_TRUE(fs::exists(tmp / "rep1" / "report.md"));
  for (const char* png :
       {"trajectories-corridor.png", "trajectories-office-a.png", "error-office-a.png", "success.png"}) {
    EXPECT_NO_THROW((void)decode_image(test::read_text(tmp / "rep1" / png), png)) << png;
  }
}

TEST(EvaluateCmd, TrackingConfigMakesEveryRunSucceed) {
  TempDir tmp;
  const fs::path map = test::write_office_map(tmp.path());
  const fs::path log = test::write_office_log(tmp / "corridor.jsonl", {{1, 1}, {4, 1}});
  const fs::path config = test::write_tracking_config(tmp / "localizer.json", {1, 1, 0});
  const auto r = run_floorcue("evaluate " + shell_quote(map) + " " + shell_quote(log) +
                              " --methods mcl,smcl --runs 2 --particles 300 -q --config " +
                              shell_quote(config) + " -o " + shell_quote(tmp / "rep"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");  // -q
  const auto doc = parse_json(test::read_text(tmp / "rep" / "report.json"), "report.json");
  for (const auto& run : doc["runs"]) {
    EXPECT_EQ(run["success"], true) << run.dump();
    EXPECT_LT(run["ate_m"].get<double>(), 0.2) << run.dump();
  }
  EXPECT_EQ(doc["methods"][0]["success_rate"], 1.0);
}

}  // namespace
}  // namespace floorcue
