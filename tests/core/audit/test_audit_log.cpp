#include "core/audit/audit_log.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/common/error.hpp"
#include "core/localization/random.hpp"

namespace floorcue {
namespace {

TEST(ParsePoseAssignments, SplitsAtTheEqualsSignThatNamesAGivenLog) {
  const std::vector<std::string> logs = {"a.jsonl", "dir=1/b.jsonl"};
  const auto m = parse_pose_assignments({"a.jsonl=est.tum", "dir=1/b.jsonl=x=y.tum"}, logs);
  ASSERT_EQ(m.size(), 2U);
  EXPECT_EQ(m.at("a.jsonl"), "est.tum");
  EXPECT_EQ(m.at("dir=1/b.jsonl"), "x=y.tum");
}

TEST(ParsePoseAssignments, RefusesUnknownLogsEmptyPathsAndRepeats) {
  const std::vector<std::string> logs = {"a.jsonl"};
  EXPECT_THROW((void)parse_pose_assignments({"b.jsonl=est.tum"}, logs), Error);
  EXPECT_THROW((void)parse_pose_assignments({"a.jsonl"}, logs), Error);
  EXPECT_THROW((void)parse_pose_assignments({"a.jsonl="}, logs), Error);
  EXPECT_THROW((void)parse_pose_assignments({"a.jsonl=1.tum", "a.jsonl=2.tum"}, logs), Error);
}

// Fuzz-style: random strings over the characters that matter either parse into an assignment
// of a given log to a non-empty path that rebuilds the input, or are a floorcue::Error.
TEST(ParsePoseAssignments, RandomInputIsParsedOrRefusedNeverElse) {
  const std::vector<std::string> logs = {"a", "a=", "=b", "a=b"};
  const std::string alphabet = "ab=/.";
  Rng rng(22);
  int parsed = 0;
  for (int i = 0; i < 5000; ++i) {
    std::string v;
    const auto n = static_cast<int>(rng.below(9));
    for (int k = 0; k < n; ++k) v += alphabet[rng.below(alphabet.size())];
    try {
      const auto m = parse_pose_assignments({v}, logs);
      ASSERT_EQ(m.size(), 1U);
      const auto& [log, tum] = *m.begin();
      EXPECT_NE(std::find(logs.begin(), logs.end(), log), logs.end());
      EXPECT_FALSE(tum.empty());
      EXPECT_EQ(log + "=" + tum, v);
      ++parsed;
    } catch (const Error&) {
    }
  }
  EXPECT_GT(parsed, 100);
}

}  // namespace
}  // namespace floorcue
