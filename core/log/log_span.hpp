#pragma once

#include <filesystem>

namespace floorcue {

// Writes the records of `log` with from_s <= t < to_s, and its header, to `out` (atomically,
// gzip when `out` ends in ".gz"): a part of a run to calibrate on or to hold back. Returns the
// number of records written.
size_t write_log_span(const std::filesystem::path& log, double from_s, double to_s,
                      const std::filesystem::path& out);

}  // namespace floorcue
