#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "core/log/log_records.hpp"

namespace floorcue {

// One line of a log v1 file, parsed (../shared/spec/log-format-v1.md). These are the pieces
// LogReader is made of; they are public for the fuzzers and for tools that read single lines.
//
// Every error is a floorcue::Error naming the file, the line and the field (a JSON pointer,
// e.g. "/objects/2/bbox") and what was expected. Unknown fields are ignored everywhere.

// Parses line 1. `line_number` is used in errors only.
[[nodiscard]] LogHeader parse_log_header(std::string_view line, const std::string& file, int line_number);

struct ParsedLine {
  std::optional<LogRecord> record;  // empty for a record of an unknown type (ignored)
  std::optional<double> t_s;        // the record's `t`, when it has a numeric one
};

// Parses a record line; lidar and camera ids are resolved against `header` (an unknown id is
// an error). A blank line gives an empty ParsedLine.
[[nodiscard]] ParsedLine parse_log_record(std::string_view line, const LogHeader& header,
                                          const std::string& file, int line_number);

// True when the line holds nothing but whitespace (blank lines are ignored).
[[nodiscard]] bool is_blank_line(std::string_view line);

}  // namespace floorcue
