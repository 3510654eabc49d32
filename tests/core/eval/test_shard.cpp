// Shard: the K/N slices of an evaluation's runs.
#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/eval/shard.hpp"

namespace floorcue {
namespace {

TEST(Shard, EveryJobIsInExactlyOneShardOfNearlyEqualSize) {
  for (size_t jobs = 0; jobs <= 40; ++jobs) {
    for (int n = 1; n <= 9; ++n) {
      std::vector<int> owners(jobs, 0);
      size_t smallest = jobs;
      size_t largest = 0;
      size_t next = 0;
      for (int k = 1; k <= n; ++k) {
        const Shard s{k, n};
        EXPECT_EQ(s.first_job(jobs), next) << k << "/" << n << " of " << jobs;  // contiguous, in order
        next = s.end_job(jobs);
        smallest = std::min(smallest, s.end_job(jobs) - s.first_job(jobs));
        largest = std::max(largest, s.end_job(jobs) - s.first_job(jobs));
        for (size_t j = 0; j < jobs; ++j) owners[j] += s.holds(j, jobs) ? 1 : 0;
      }
      EXPECT_EQ(next, jobs);
      EXPECT_LE(largest - smallest, 1U) << n << " shards of " << jobs;
      for (size_t j = 0; j < jobs; ++j) EXPECT_EQ(owners[j], 1) << "job " << j << ", " << n << " shards";
    }
  }
}

TEST(Shard, ParsesKOfNAndRefusesAnythingElse) {
  const Shard s = parse_shard("3/16");
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.count, 16);
  EXPECT_EQ(s.to_string(), "3/16");
  EXPECT_EQ(partial_file_name(s), "part-3-of-16.json");
  for (const char* bad : {"", "3", "/4", "3/", "0/4", "5/4", "-1/4", "1/0", "1/4x", " 1/4", "a/b", "1//4"}) {
    EXPECT_THROW((void)parse_shard(bad), Error) << "'" << bad << "'";
  }
}

}  // namespace
}  // namespace floorcue
