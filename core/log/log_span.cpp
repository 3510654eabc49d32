#include "core/log/log_span.hpp"

#include "core/log/log_reader.hpp"
#include "core/log/log_writer.hpp"

namespace floorcue {

size_t write_log_span(const std::filesystem::path& log, double from_s, double to_s,
                      const std::filesystem::path& out) {
  LogReader reader(log);
  LogWriter writer(out, reader.header());
  size_t n = 0;
  while (const std::optional<LogRecord> r = reader.next()) {
    const double t = record_time_s(*r);
    if (t < from_s) continue;
    if (t >= to_s) break;  // records are in time order (the reader checks)
    writer.write(*r);
    ++n;
  }
  writer.close();
  return n;
}

}  // namespace floorcue
