// floorcue evaluate / compare --shard K/N and merge: the merged report is the unsharded one,
// byte for byte (timings.json apart); a missing, repeated or foreign shard, or an input changed
// since the shards ran, stops the merge with a message naming it.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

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

// Every file of a report folder but timings.json (wall-clock times), by relative path.
std::map<std::string, std::string> report_files(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file() && e.path().filename() != "timings.json") {
      files[e.path().lexically_relative(dir).generic_string()] = test::read_text(e.path());
    }
  }
  return files;
}

void expect_same_reports(const fs::path& whole, const fs::path& merged) {
  const auto a = report_files(whole);
  const auto b = report_files(merged);
  std::vector<std::string> names_a, names_b;
  for (const auto& [name, text] : a) names_a.push_back(name);
  for (const auto& [name, text] : b) names_b.push_back(name);
  ASSERT_EQ(names_a, names_b);
  for (const auto& [name, text] : a) EXPECT_TRUE(text == b.at(name)) << name << " differs";
}

std::string parts(const fs::path& dir, int n, const std::vector<int>& which) {
  std::string out;
  for (int k : which) {
    out += " " + shell_quote(dir / ("part-" + std::to_string(k) + "-of-" + std::to_string(n) + ".json"));
  }
  return out;
}

TEST(ShardCmd, EvaluateShardsMergeToTheUnshardedReportByteForByte) {
  TempDir tmp;
  const fs::path map = test::write_office_map(tmp.path());
  const auto logs = test::write_office_logs(tmp.path());
  // 2 logs x 2 methods x 2 runs = 8 runs in shards of 2, 3 and 3.
  const std::string args = "evaluate " + shell_quote(map) + " " + shell_quote(logs[0]) + " " +
                           shell_quote(logs[1]) + " --methods mcl,hsmcl --runs 2 --particles 300 --seed 5 -q";
  auto r = run_floorcue(args + " -o " + shell_quote(tmp / "whole"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (int k = 1; k <= 3; ++k) {
    r = run_floorcue(args + " --shard " + std::to_string(k) + "/3 -o " + shell_quote(tmp / "parts"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("part-" + std::to_string(k) + "-of-3.json"), std::string::npos) << r.out;
  }
  const auto part1 = parse_json(test::read_text(tmp / "parts" / "part-1-of-3.json"), "part-1-of-3.json");
  ASSERT_EQ(part1["evaluation"]["runs"].size(), 2U);
  EXPECT_EQ(part1["evaluation"]["runs"][1]["job"], 1);
  EXPECT_EQ(part1["shard"]["count"], 3);
  r = run_floorcue("evaluate merge" + parts(tmp / "parts", 3, {3, 1, 2}) + " -o " +
                   shell_quote(tmp / "merged"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("merged 3 partial results: 8 runs"), std::string::npos) << r.out;
  expect_same_reports(tmp / "whole", tmp / "merged");
  const auto timings = parse_json(test::read_text(tmp / "merged" / "timings.json"), "timings.json");
  EXPECT_EQ(timings["runs"].size(), 8U);
}

TEST(ShardCmd, CompareShardsMergeToTheUnshardedComparisonByteForByte) {
  TempDir tmp;
  const fs::path a = test::write_office_map(tmp.path());
  const fs::path b = test::write_renamed_copy(a, tmp / "office-b.floorcue.json");
  const fs::path log = test::write_office_log(tmp / "corridor.jsonl", {{1, 1}, {4, 1}});
  const fs::path config = test::write_tracking_config(tmp / "localizer.json", {1, 1, 0});
  // 2 maps x 1 log x 2 methods x 2 runs = 8 runs: shards 1, 2 run MAP_A's, 3, 4 MAP_B's.
  const std::string args = "compare " + shell_quote(a) + " " + shell_quote(b) + " --logs " +
                           shell_quote(log) + " --methods mcl,smcl --runs 2 --particles 300 -q --config " +
                           shell_quote(config);
  auto r = run_floorcue(args + " -o " + shell_quote(tmp / "whole"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (int k = 1; k <= 4; ++k) {
    r = run_floorcue(args + " --shard " + std::to_string(k) + "/4 -o " + shell_quote(tmp / "parts"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const auto part3 = parse_json(test::read_text(tmp / "parts" / "part-3-of-4.json"), "part-3-of-4.json");
  EXPECT_EQ(part3["a"]["runs"].size(), 0U);
  EXPECT_EQ(part3["b"]["runs"].size(), 2U);
  r = run_floorcue("compare merge" + parts(tmp / "parts", 4, {1, 2, 3, 4}) + " -o " +
                   shell_quote(tmp / "merged"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("no significant change"), std::string::npos) << r.out;
  expect_same_reports(tmp / "whole", tmp / "merged");
  EXPECT_TRUE(fs::exists(tmp / "merged" / "b" / "timings.json"));
}

class ShardMergeErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    map_ = test::write_office_map(tmp_.path());
    log_ = test::write_office_log(tmp_ / "corridor.jsonl", {{1, 1}, {4, 1}});
    for (int k = 1; k <= 3; ++k) ASSERT_EQ(shard(k, "parts", 5).exit_code, 0);
  }
  // Shard k of 3 of mcl x 3 runs on the corridor, seeds from `seed`.
  test::CommandResult shard(int k, const std::string& out, int seed) {
    return run_floorcue("evaluate " + shell_quote(map_) + " " + shell_quote(log_) +
                        " --methods mcl --runs 3 --particles 200 -q --seed " + std::to_string(seed) +
                        " --shard " + std::to_string(k) + "/3 -o " + shell_quote(tmp_ / out));
  }
  test::CommandResult merge(const std::string& partials) {
    return run_floorcue("evaluate merge" + partials + " -o " + shell_quote(tmp_ / "merged"));
  }
  TempDir tmp_;
  fs::path map_;
  fs::path log_;
};

TEST_F(ShardMergeErrors, AMissingShardIsNamedAndNoReportIsWritten) {
  const auto r = merge(parts(tmp_ / "parts", 3, {1, 3}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("shard 2/3 (part-2-of-3.json) is missing"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp_ / "merged" / "report.json"));
  const auto two = merge(parts(tmp_ / "parts", 3, {2}));
  EXPECT_NE(two.err.find("shards 1/3 (part-1-of-3.json), 3/3 (part-3-of-3.json) are missing"),
            std::string::npos)
      << two.err;
}

TEST_F(ShardMergeErrors, ARepeatedShardIsNamed) {
  const auto r = merge(parts(tmp_ / "parts", 3, {1, 2, 3, 2}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("shard 2/3 again"), std::string::npos) << r.err;
}

TEST_F(ShardMergeErrors, AShardOfAnotherEvaluationIsNamed) {
  ASSERT_EQ(shard(2, "other", 9).exit_code, 0);
  const auto r = merge(parts(tmp_ / "parts", 3, {1, 3}) + parts(tmp_ / "other", 3, {2}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("other/part-2-of-3.json: not a shard of the same evaluation"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("parameters"), std::string::npos) << r.err;
}

TEST_F(ShardMergeErrors, ALogChangedSinceTheShardsRanIsNamed) {
  test::write_office_log(log_, {{1, 1}, {3, 1}});
  const auto r = merge(parts(tmp_ / "parts", 3, {1, 2, 3}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("corridor.jsonl: changed since the shards read it"), std::string::npos) << r.err;
}

TEST_F(ShardMergeErrors, AMapChangedSinceTheShardsRanIsNamed) {
  SemanticMap map = load_semantic_map(map_);
  map.levels[0].objects[0].rect.x_min_m += 0.2;  // one door drawn wider
  save_semantic_map(map, map_);
  const auto r = merge(parts(tmp_ / "parts", 3, {1, 2, 3}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("office.floorcue.json: not the map the shards localized in"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(tmp_ / "merged" / "report.json"));
}

TEST_F(ShardMergeErrors, ShardsOfDifferentCountsAreRefused) {
  ASSERT_EQ(run_floorcue("evaluate " + shell_quote(map_) + " " + shell_quote(log_) +
                         " --methods mcl --runs 3 --particles 200 -q --seed 5 --shard 2/2 -o " +
                         shell_quote(tmp_ / "halves"))
                .exit_code,
            0);
  const auto r = merge(parts(tmp_ / "parts", 3, {1, 2, 3}) + parts(tmp_ / "halves", 2, {2}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("halves/part-2-of-2.json: shard 2/2, but "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("part-1-of-3.json is shard 1/3: the partials come from splits into different numbers"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(tmp_ / "merged" / "report.json"));
}

TEST_F(ShardMergeErrors, AShardBeyondItsCountIsRefused) {
  // Shard 4 of 3 (a partial whose index was edited: the index is checked before the fingerprint).
  const fs::path part = tmp_ / "parts" / "part-3-of-3.json";
  auto doc = parse_json(test::read_text(part), part.string());
  ASSERT_EQ(doc["shard"]["index"], 3);
  ASSERT_EQ(doc["shard"]["count"], 3);
  doc["shard"]["index"] = 4;
  test::write_text(tmp_ / "part-4-of-3.json", dump_canonical(doc));
  const auto r = merge(parts(tmp_ / "parts", 3, {1, 2, 3}) + " " + shell_quote(tmp_ / "part-4-of-3.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("part-4-of-3.json: shard 4 of 3 does not exist"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp_ / "merged" / "report.json"));
}

TEST_F(ShardMergeErrors, AnEditedPartialIsRefused) {
  const fs::path part = tmp_ / "parts" / "part-2-of-3.json";
  std::string text = test::read_text(part);
  const std::string from = "\"runs\": 3";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "\"runs\": 4");
  test::write_text(part, text);
  const auto r = merge(parts(tmp_ / "parts", 3, {1, 2, 3}));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("part-2-of-3.json: its fingerprint does not match"), std::string::npos) << r.err;
}

TEST_F(ShardMergeErrors, AFailedShardWritesNoPartial) {
  const auto r = run_floorcue("evaluate " + shell_quote(map_) + " " + shell_quote(tmp_ / "missing.jsonl") +
                              " --methods mcl -q --shard 1/2 -o " + shell_quote(tmp_ / "failed"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(tmp_ / "failed" / "part-1-of-2.json"));
}

TEST(ShardCmd, BadShardOrPartialIsAClearErrorWithExitTwo) {
  TempDir tmp;
  const fs::path map = test::write_office_map(tmp.path());
  const fs::path log = test::write_office_log(tmp / "corridor.jsonl", {{1, 1}, {2, 1}});
  const std::string eval = "evaluate " + shell_quote(map) + " " + shell_quote(log) + " --methods mcl -o " +
                           shell_quote(tmp / "out") + " --shard ";
  for (const auto& [shard, message] :
       std::vector<std::pair<std::string, std::string>>{{"0/3", "between 1 and N = 3"},
                                                        {"4/3", "between 1 and N = 3"},
                                                        {"2", "expected K/N"},
                                                        {"a/b", "expected K/N"},
                                                        {"1/0", "at least 1"}}) {
    const auto r = run_floorcue(eval + shard);
    EXPECT_EQ(r.exit_code, 2) << shard;
    EXPECT_NE(r.err.find(message), std::string::npos) << shard << ": " << r.err;
  }
  test::write_text(tmp / "not-a-part.json", "{\"format\": \"floorcue-eval-report\"}\n");
  auto r = run_floorcue("evaluate merge " + shell_quote(tmp / "not-a-part.json") + " -o " +
                        shell_quote(tmp / "m"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not-a-part.json"), std::string::npos) << r.err;
  r = run_floorcue("evaluate merge " + shell_quote(tmp / "none.json") + " -o " + shell_quote(tmp / "m"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("none.json"), std::string::npos) << r.err;
  r = run_floorcue("compare " + shell_quote(map) + " " + shell_quote(map) +
                   " --simulate 2 --methods mcl --shard 1/2 -o " + shell_quote(tmp / "c"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--shard needs --logs"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace floorcue
