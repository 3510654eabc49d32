#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/eval/metrics.hpp"
#include "core/log/log_records.hpp"

namespace floorcue {

// What the metrics need from a log: its ground truth and its time span (first and last record).
struct LogTruth {
  std::vector<GroundTruthRecord> ground_truth;
  TimeSpan span;
  size_t records = 0;
};

// Reads the log once. floorcue::Error (naming the file) when it cannot be read or has no
// ground-truth records: such a log cannot be evaluated.
[[nodiscard]] LogTruth read_log_truth(const std::filesystem::path& log);

// "tour" for "logs/tour.jsonl.gz" (".gz", then ".jsonl" or ".json" are dropped).
[[nodiscard]] std::string log_stem(const std::filesystem::path& log);

}  // namespace floorcue
