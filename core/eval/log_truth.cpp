#include "core/eval/log_truth.hpp"

#include "core/common/error.hpp"
#include "core/log/log_reader.hpp"

namespace floorcue {

LogTruth read_log_truth(const std::filesystem::path& log) {
  LogTruth out;
  LogReader reader(log);
  bool first = true;
  while (std::optional<LogRecord> record = reader.next()) {
    const double t_s = record_time_s(*record);
    if (first) out.span.start_s = t_s;
    first = false;
    out.span.end_s = t_s;
    ++out.records;
    if (const auto* gt = std::get_if<GroundTruthRecord>(&*record)) out.ground_truth.push_back(*gt);
  }
  if (out.ground_truth.empty()) {
    throw Error("the log has no ground-truth records: it cannot be evaluated", {log.string()});
  }
  return out;
}

std::string log_stem(const std::filesystem::path& log) {
  std::filesystem::path name = log.filename();
  if (name.extension() == ".gz") name = name.stem();
  if (name.extension() == ".jsonl" || name.extension() == ".json") name = name.stem();
  return name.string();
}

}  // namespace floorcue
