// Comparing two maps: the verdict rule and the per-room grouping.
#include <gtest/gtest.h>

#include "core/common/atomic_write.hpp"
#include "core/common/json_text.hpp"
#include "core/common/schema.hpp"
#include "core/eval/compare.hpp"
#include "tests/core/eval/eval_test_world.hpp"

namespace floorcue {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

RunSummary summary(size_t runs, size_t successes, std::optional<double> ate_m, std::optional<double> conv_s) {
  RunSummary s;
  s.runs = runs;
  s.successes = successes;
  s.mean_ate_m = ate_m;
  s.mean_ate_rad = ate_m;
  s.mean_convergence_s = conv_s;
  return s;
}

std::string verdict(const RunSummary& a, const RunSummary& b) {
  return comparison_verdict({"all", a, b}, {});
}

TEST(ComparisonVerdict, SuccessRateDecidesFirst) {
  EXPECT_EQ(verdict(summary(10, 6, 0.25, 30.0), summary(10, 8, 0.22, 25.9)),
            "MAP_B localizes better: success +20 pp, ATE -0.030 m, convergence -4.1 s");
  EXPECT_EQ(verdict(summary(10, 8, 0.20, 20.0), summary(10, 5, 0.10, 10.0))
                .rfind("MAP_B localizes worse: success -30 pp", 0),
            0U);
  // Exactly 5 pp is a change.
  EXPECT_EQ(
      verdict(summary(20, 12, 0.2, 10.0), summary(20, 13, 0.2, 10.0)).rfind("MAP_B localizes better", 0), 0U);
}

TEST(ComparisonVerdict, AteDecidesWhenSuccessBarelyMoves) {
  EXPECT_EQ(
      verdict(summary(100, 50, 0.20, 10.0), summary(100, 52, 0.18, 10.0)).rfind("MAP_B localizes better", 0),
      0U);
  EXPECT_EQ(
      verdict(summary(100, 50, 0.20, 10.0), summary(100, 50, 0.23, 10.0)).rfind("MAP_B localizes worse", 0),
      0U);
}

TEST(ComparisonVerdict, SmallChangesAreNoSignificantChange) {
  EXPECT_EQ(verdict(summary(100, 50, 0.200, 10.0), summary(100, 54, 0.195, 9.0)),
            "no significant change: success +4 pp, ATE -0.005 m, convergence -1.0 s");
  // No successful run on either side: no ATE to compare.
  EXPECT_EQ(verdict(summary(10, 0, std::nullopt, std::nullopt), summary(10, 0, std::nullopt, std::nullopt)),
            "no significant change: success +0 pp, ATE -, convergence -");
}

TEST(CompareMaps, SameMapTwiceIsNoChangeAndRoomsComeFromMapB) {
  TempDir tmp;
  const fs::path path_a = test::write_office_map(tmp.path());
  const SemanticMap a = load_semantic_map(path_a);
  SemanticMap b = a;
  b.levels[0].find_room(1)->name = "hall";  // only names differ: the same runs
  const fs::path log = test::write_office_log(tmp / "corridor.jsonl", {{1, 1}, {4, 1}});
  CompareOptions o;
  o.output_dir = tmp / "cmp";
  o.evaluation.methods = {Method::kMcl};
  o.evaluation.runs = 2;
  o.evaluation.localizer.particles = 300;
  o.evaluation.localizer.initial_pose = InitialPose{{1, 1, 0}, {0.05, 0.05, 0.02}};
  o.evaluation.threads = 2;
  const Comparison c = compare_maps({&a, path_a}, {&b, tmp / "b.floorcue.json"}, {log}, o);
  EXPECT_EQ(c.overall.a.runs, 2U);
  EXPECT_EQ(c.overall.b.successes, c.overall.a.successes);
  EXPECT_EQ(c.overall.success_change_pp(), 0.0);
  ASSERT_TRUE(c.overall.ate_change_m());
  EXPECT_EQ(*c.overall.ate_change_m(), 0.0);
  EXPECT_EQ(c.verdict.rfind("no significant change", 0), 0U) << c.verdict;
  ASSERT_EQ(c.rooms.size(), 1U);
  EXPECT_EQ(c.rooms[0].label, "hall (#1)");
  EXPECT_EQ(c.rooms[0].b.runs, 2U);
  ASSERT_EQ(c.methods.size(), 1U);
  EXPECT_EQ(c.methods[0].label, "mcl");
  write_comparison_report(c, o);
  const auto doc = parse_json(read_file(tmp / "cmp" / "compare.json"), "compare.json");
  EXPECT_TRUE(schema_violations(doc, "compare-report.schema.json").empty());
  EXPECT_EQ(doc["verdict"], c.verdict);
  EXPECT_EQ(doc["rooms"][0]["label"], "hall (#1)");
  EXPECT_TRUE(fs::exists(tmp / "cmp" / "a" / "report.json"));
  EXPECT_TRUE(fs::exists(tmp / "cmp" / "b" / "runs" / "corridor-mcl-1.tum"));
  EXPECT_NE(read_file(tmp / "cmp" / "compare.md").find("**" + c.verdict + "**"), std::string::npos);
}

}  // namespace
}  // namespace floorcue
