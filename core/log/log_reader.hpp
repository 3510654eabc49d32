#pragma once

#include <cstddef>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "core/log/log_records.hpp"

namespace floorcue {

// Streams a log v1 file (../shared/spec/log-format-v1.md), `.jsonl` or `.jsonl.gz` (zlib reads
// both; compression is detected from the content, not the name). Memory use is one line at a
// time, so a log larger than memory is fine.
//
// The constructor reads the header (line 1; leading blank lines are skipped); next() returns
// the records in file order. Unknown record types and unknown fields are skipped. Errors are
// floorcue::Error naming the file, the line and the field: a malformed line, a missing
// required field, an unknown lidar or camera id, a scan of the wrong length, a `t` smaller
// than an earlier record's (timestamps must not go backwards).
// The longest line LogReader accepts; a longer one is an error naming the line, raised once
// this many bytes are read (the line is never held whole). Spec lines are a few kB.
inline constexpr size_t kMaxLogLineBytes = size_t{64} << 20;

class LogReader {
 public:
  explicit LogReader(const std::filesystem::path& path);
  ~LogReader();
  LogReader(const LogReader&) = delete;
  LogReader& operator=(const LogReader&) = delete;

  [[nodiscard]] const LogHeader& header() const { return header_; }
  // The next record, or nullopt at the end of the file.
  [[nodiscard]] std::optional<LogRecord> next();
  // 1-based line number of the line last read.
  [[nodiscard]] int line_number() const { return line_number_; }
  // Fraction of the file consumed so far, in [0, 1] (compressed bytes for .gz).
  [[nodiscard]] double progress() const;
  [[nodiscard]] const std::string& file() const { return file_; }

 private:
  bool read_line();  // into line_; false at end of file

  struct Gz;
  std::unique_ptr<Gz> gz_;
  std::string file_;
  std::string line_;
  int line_number_ = 0;
  double file_size_ = 0.0;
  double last_t_s_ = -std::numeric_limits<double>::infinity();
  int last_t_line_ = 0;
  LogHeader header_;
};

}  // namespace floorcue
