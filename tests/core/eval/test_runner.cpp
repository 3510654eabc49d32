// The evaluation runner and its report on small synthetic logs.
#include <gtest/gtest.h>

#include "core/common/atomic_write.hpp"
#include "core/common/error.hpp"
#include "core/common/json_text.hpp"
#include "core/common/schema.hpp"
#include "core/eval/report.hpp"
#include "core/eval/runner.hpp"
#include "core/eval/summary.hpp"
#include "core/render/png.hpp"
#include "tests/core/eval/eval_test_world.hpp"

namespace floorcue {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

EvaluationOptions small_options(const fs::path& runs_dir, std::vector<Method> methods, int threads) {
  EvaluationOptions o;
  o.methods = std::move(methods);
  o.runs = 2;
  o.localizer.particles = 300;
  o.localizer.seed = 11;
  o.threads = threads;
  o.runs_dir = runs_dir;
  return o;
}

TEST(RunEvaluation, SameSeedsSameResultsOnAnyThreadCount) {
  TempDir tmp;
  const fs::path map_path = test::write_office_map(tmp.path());
  const SemanticMap map = load_semantic_map(map_path);
  const auto logs = test::write_office_logs(tmp.path());
  std::vector<std::string> notes;
  EvaluationOptions o1 = small_options(tmp / "r1", {Method::kMcl, Method::kHsmcl}, 1);
  o1.on_note = [&](const std::string& n) { notes.push_back(n); };
  const EvaluationResult a = run_evaluation(map, map_path, logs, o1);
  const EvaluationResult b = run_evaluation(map, map_path, logs, small_options(tmp / "r2", o1.methods, 2));
  ASSERT_EQ(a.results.size(), 2U * 2U * 2U);  // logs x methods x runs
  ASSERT_EQ(b.results.size(), a.results.size());
  for (size_t i = 0; i < a.results.size(); ++i) {
    const EvaluatedRun& ra = a.results[i];
    const EvaluatedRun& rb = b.results[i];
    EXPECT_EQ(ra.log, rb.log);
    EXPECT_EQ(ra.method, rb.method);
    EXPECT_EQ(ra.seed, 11U + static_cast<uint64_t>(ra.run));
    EXPECT_FALSE(ra.estimate.empty());
    EXPECT_EQ(read_file(ra.tum), read_file(rb.tum)) << ra.tum;
    EXPECT_EQ(ra.metrics.success, rb.metrics.success);
    EXPECT_EQ(ra.metrics.ate_m, rb.metrics.ate_m);
  }
  EXPECT_EQ(a.logs[0].name, "corridor");
  EXPECT_EQ(a.logs[1].name, "office-a");
  EXPECT_EQ(a.results[0].tum.filename(), "corridor-mcl-0.tum");
  // Two seeds give two different runs.
  EXPECT_NE(read_file(a.results[0].tum), read_file(a.results[1].tum));
  // hsmcl's classifier was trained leave-one-log-out, and said so.
  EXPECT_NE(a.logs[0].room_source.find("trained on the other logs"), std::string::npos)
      << a.logs[0].room_source;
  bool said = false;
  for (const std::string& n : notes) said = said || n.find("leave-one-log-out") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST(RunEvaluation, TrackingFromTheTruePoseSucceeds) {
  TempDir tmp;
  const fs::path map_path = test::write_office_map(tmp.path());
  const SemanticMap map = load_semantic_map(map_path);
  const fs::path log = test::write_office_log(tmp / "corridor.jsonl", {{1, 1}, {4, 1}});
  EvaluationOptions o = small_options(tmp / "runs", {Method::kMcl, Method::kSmcl}, 2);
  o.localizer.initial_pose = InitialPose{{1, 1, 0}, {0.05, 0.05, 0.02}};
  const EvaluationResult r = run_evaluation(map, map_path, {log}, o);
  for (const EvaluatedRun& run : r.results) {
    EXPECT_TRUE(run.metrics.success) << to_string(run.method) << " run " << run.run;
    ASSERT_TRUE(run.metrics.ate_m);
    EXPECT_LT(*run.metrics.ate_m, 0.2);
    ASSERT_TRUE(run.metrics.truth_at_convergence);
    EXPECT_NEAR(run.metrics.truth_at_convergence->x_m, 1.0, 0.3);
  }
  const RunSummary s = summarize(select_runs(r, Method::kMcl));
  EXPECT_EQ(s.runs, 2U);
  EXPECT_EQ(s.successes, 2U);
  EXPECT_EQ(stable_ate(r, Method::kSmcl).stable_logs, 1U);
}

TEST(WriteEvaluationReport, WritesValidJsonMarkdownAndDecodablePlots) {
  TempDir tmp;
  const fs::path map_path = test::write_office_map(tmp.path());
  const SemanticMap map = load_semantic_map(map_path);
  const fs::path log = test::write_office_log(tmp / "corridor.jsonl", {{1, 1}, {4, 1}});
  std::vector<std::string> notes;
  EvaluationOptions o = small_options(tmp / "report" / "runs", {Method::kMcl, Method::kHmcl}, 2);
  o.on_note = [&](const std::string& n) { notes.push_back(n); };
  const EvaluationResult r = run_evaluation(map, map_path, {log}, o);
  ASSERT_FALSE(notes.empty());
  EXPECT_NE(notes[0].find("initialise uniformly"), std::string::npos) << notes[0];
  write_evaluation_report(r, map, tmp / "report");
  const std::string text = read_file(tmp / "report" / "report.json");
  const auto doc = parse_json(text, "report.json");
  EXPECT_TRUE(schema_violations(doc, "eval-report.schema.json").empty());
  EXPECT_EQ(doc["runs"].size(), 4U);
  EXPECT_EQ(doc["runs"][0]["trajectory"], "runs/corridor-mcl-0.tum");
  EXPECT_EQ(doc["methods"][1]["method"], "hmcl");
  EXPECT_EQ(doc["methods"][1]["hierarchy"], true);
  const std::string md = read_file(tmp / "report" / "report.md");
  EXPECT_NE(md.find("(Table III)"), std::string::npos);
  EXPECT_NE(md.find("(Table IV)"), std::string::npos);
  EXPECT_NE(md.find("| hmcl | yes | no |"), std::string::npos) << md;
  for (const char* png : {"trajectories-corridor.png", "error-corridor.png", "success.png"}) {
    const cv::Mat img = decode_image(read_file(tmp / "report" / png), png);
    EXPECT_GT(img.cols, 100) << png;
    EXPECT_GT(img.rows, 100) << png;
  }
  // An invalid document is refused by the schema (the test can fail).
  auto bad = doc;
  bad["runs"][0]["method"] = "ekf";
  EXPECT_FALSE(schema_violations(bad, "eval-report.schema.json").empty());
}

TEST(WriteEvaluationReport, TrackingAddsTableSixWithTheAteOfEveryRun) {
  TempDir tmp;
  const fs::path map_path = test::write_office_map(tmp.path());
  const SemanticMap map = load_semantic_map(map_path);
  const fs::path log = test::write_office_log(tmp / "corridor.jsonl", {{1, 1}, {4, 1}});
  EvaluationOptions o = small_options(tmp / "report" / "runs", {Method::kMcl}, 2);
  const EvaluationResult global = run_evaluation(map, map_path, {log}, o);
  EXPECT_EQ(evaluation_markdown(global).find("Table VI"), std::string::npos)
      << "global runs have no Table VI";

  o.track_std = Pose2{0.05, 0.05, 0.02};
  EvaluationResult r = run_evaluation(map, map_path, {log}, o);
  ASSERT_EQ(r.results.size(), 2U);
  // One run counts as failed (Sec. IV-B) but keeps its ATE: Table VI averages both.
  r.results[1].metrics.success = false;
  r.results[0].metrics.ate_m = 0.1;
  r.results[0].metrics.ate_rad = 0.01;
  r.results[1].metrics.ate_m = 0.3;
  r.results[1].metrics.ate_rad = 0.03;
  const std::string md = evaluation_markdown(r);
  const size_t table = md.find("## Tracking ATE per sequence, all runs (Table VI)");
  ASSERT_NE(table, std::string::npos) << md;
  EXPECT_NE(md.find("| corridor | 0.200 m / 0.020 rad (2) |", table), std::string::npos) << md.substr(table);
  EXPECT_NE(md.find("| all | 0.200 m / 0.020 rad (2) |", table), std::string::npos) << md.substr(table);
}

TEST(RunEvaluation, LogWithoutGroundTruthIsAnError) {
  TempDir tmp;
  const fs::path map_path = test::write_office_map(tmp.path());
  const SemanticMap map = load_semantic_map(map_path);
  {
    LogWriter w(tmp / "blind.jsonl", test::youbot_rig(91));
    w.write(OdomRecord{0.0, {}});
    w.close();
  }
  try {
    (void)run_evaluation(map, map_path, {tmp / "blind.jsonl"},
                         small_options(tmp / "runs", {Method::kMcl}, 1));
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no ground-truth"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("blind.jsonl"), std::string::npos) << e.what();
  }
}

TEST(MethodsFromList, ParsesNamesAndRejectsUnknownOrRepeated) {
  EXPECT_EQ(methods_from_list("mcl,hsmcl"), (std::vector<Method>{Method::kMcl, Method::kHsmcl}));
  EXPECT_EQ(methods_from_list("amcl,mcl"), (std::vector<Method>{Method::kAmcl, Method::kMcl}));
  EXPECT_THROW((void)methods_from_list("mcl,ekf"), Error);
  EXPECT_THROW((void)methods_from_list("mcl,mcl"), Error);
  EXPECT_THROW((void)methods_from_list(""), Error);
}

}  // namespace
}  // namespace floorcue
