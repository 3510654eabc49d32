#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace floorcue {

// One of N deterministic slices of an evaluation's runs (`floorcue evaluate --shard K/N`,
// docs/evaluation.md "Many logs, many machines"). The runs, in report order (log, method, run),
// are cut into N contiguous blocks whose sizes differ by at most one: shard K holds the jobs
// floor((K-1) J / N) <= j < floor(K J / N) of J. Contiguous blocks keep a shard on few logs and
// mix the methods, whose costs differ, in every shard.
struct Shard {
  int index = 1;  // K, from 1
  int count = 1;  // N

  [[nodiscard]] size_t first_job(size_t jobs) const;  // the block [first_job, end_job)
  [[nodiscard]] size_t end_job(size_t jobs) const;
  [[nodiscard]] bool holds(size_t job, size_t jobs) const {
    return job >= first_job(jobs) && job < end_job(jobs);
  }
  [[nodiscard]] std::string to_string() const;  // "2/4"
};

// "K/N" with 1 <= K <= N; floorcue::Error saying what is wrong otherwise.
[[nodiscard]] Shard parse_shard(std::string_view text);

// "part-K-of-N.json": the partial result a shard writes into its output folder.
[[nodiscard]] std::string partial_file_name(const Shard& shard);

}  // namespace floorcue
