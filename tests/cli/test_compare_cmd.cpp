// floorcue compare, end to end on the synthetic office.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/common/json_text.hpp"
#include "core/map/native_format.hpp"
#include "tests/core/eval/eval_test_world.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

namespace fs = std::filesystem;
using test::run_floorcue;
using test::shell_quote;
using test::TempDir;

TEST(CompareCmd, SameGeometryTwiceIsNoSignificantChange) {
  TempDir tmp;
  const fs::path a = test::write_office_map(tmp.path());
  const fs::path b = test::write_renamed_copy(a, tmp / "office-b.floorcue.json");
  const fs::path log = test::write_office_log(tmp / "corridor.jsonl", {{1, 1}, {4, 1}});
  const fs::path config = test::write_tracking_config(tmp / "localizer.json", {1, 1, 0});
  const auto r =
      run_floorcue("compare " + shell_quote(a) + " " + shell_quote(b) + " --logs " + shell_quote(log) +
                   " --methods mcl,smcl --runs 2 --particles 300 --threads 2 --config " +
                   shell_quote(config) + " -o " + shell_quote(tmp / "cmp"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("no significant change: success +0 pp, ATE +0.000 m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("hall (#1)"), std::string::npos) << r.out;
  const auto doc = parse_json(test::read_text(tmp / "cmp" / "compare.json"), "compare.json");
  EXPECT_EQ(doc["overall"]["a"]["runs"], 4);
  EXPECT_EQ(doc["overall"]["change"]["success_pp"], 0.0);
  EXPECT_EQ(doc["rooms"][0]["label"], "hall (#1)");
  EXPECT_EQ(doc["methods"].size(), 2U);
  EXPECT_NE(test::read_text(tmp / "cmp" / "compare.md").find("no significant change"), std::string::npos);
  EXPECT_TRUE(fs::exists(tmp / "cmp" / "a" / "report.md"));
  EXPECT_TRUE(fs::exists(tmp / "cmp" / "b" / "success.png"));
}

// Without logs, both maps are judged on logs simulated in one world (MAP_B's): the office
// whose objects tell its two identical rooms apart localizes better with smcl than the same
// floor plan with doors only. Same seeds, same verdict.
TEST(CompareCmd, SimulatedLogsJudgeBothMapsAgainstOneWorld) {
  TempDir tmp;
  const fs::path b = test::write_office_map(tmp.path());
  SemanticMap bare = load_semantic_map(b);
  std::erase_if(bare.levels[0].objects, [](const Object& o) { return o.class_name != "door"; });
  const fs::path a = tmp / "bare.floorcue.json";
  save_semantic_map(bare, a);
  const std::string cmd =
      "compare " + shell_quote(a) + " " + shell_quote(b) +
      " --simulate 3 --seed 5 --duration 40 --methods smcl --runs 2 --particles 1000 -q -o ";
  const auto r = run_floorcue(cmd + shell_quote(tmp / "cmp"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (int seed : {5, 6, 7}) {
    EXPECT_TRUE(fs::exists(tmp / "cmp" / "simulated" / ("sim-" + std::to_string(seed) + ".jsonl.gz")))
        << seed;
  }
  const auto doc = parse_json(test::read_text(tmp / "cmp" / "compare.json"), "compare.json");
  EXPECT_EQ(doc["overall"]["a"]["runs"], 6);
  EXPECT_GT(doc["overall"]["change"]["success_pp"].get<double>(), 0.0) << r.out;
  EXPECT_NE(r.out.find("MAP_B localizes better"), std::string::npos) << r.out;
  const auto again = run_floorcue(cmd + shell_quote(tmp / "cmp2"));
  ASSERT_EQ(again.exit_code, 0) << again.err;
  const auto doc2 = parse_json(test::read_text(tmp / "cmp2" / "compare.json"), "compare.json");
  EXPECT_EQ(doc2["overall"], doc["overall"]);
  EXPECT_EQ(doc2["rooms"], doc["rooms"]);
}

TEST(CompareCmd, BadInputIsAClearErrorWithExitTwo) {
  TempDir tmp;
  const fs::path a = test::write_office_map(tmp.path());
  const fs::path log = test::write_office_log(tmp / "corridor.jsonl", {{1, 1}, {2, 1}});
  const std::string maps = "compare " + shell_quote(a) + " " + shell_quote(a);
  auto r = run_floorcue(maps + " --methods mcl -o " + shell_quote(tmp / "cmp"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--logs"), std::string::npos) << r.err;
  r = run_floorcue(maps + " --logs " + shell_quote(log) + " --simulate 2 --methods mcl -o " +
                   shell_quote(tmp / "cmp"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not both"), std::string::npos) << r.err;
  r = run_floorcue("compare " + shell_quote(a) + " " + shell_quote(tmp / "nope.floorcue.json") + " --logs " +
                   shell_quote(log) + " --methods mcl -o " + shell_quote(tmp / "cmp"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nope.floorcue.json"), std::string::npos) << r.err;
  r = run_floorcue(maps + " --logs " + shell_quote(tmp / "missing.jsonl") + " --methods mcl -o " +
                   shell_quote(tmp / "cmp"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.jsonl"), std::string::npos) << r.err;
  r = run_floorcue(maps + " --logs " + shell_quote(log) + " --methods xmcl -o " + shell_quote(tmp / "cmp"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("xmcl"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "cmp" / "compare.json"));
}

}  // namespace
}  // namespace floorcue
