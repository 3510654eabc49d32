#pragma once

#include <filesystem>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "core/log/atomic_stream.hpp"
#include "core/log/log_records.hpp"

namespace floorcue {

// One line of log v1 text (no trailing newline) for the header or a record. Numbers are
// printed in the shortest form that reads back to the same double; a NaN range is null.
[[nodiscard]] std::string to_log_line(const LogHeader& header);
[[nodiscard]] std::string to_log_line(const LogRecord& record, const LogHeader& header);

// One sensor as the header describes it (also the form of a sensor rig file's sensors).
[[nodiscard]] nlohmann::ordered_json sensor_json(const LidarInfo& lidar);
[[nodiscard]] nlohmann::ordered_json sensor_json(const CameraInfo& camera);

// Writes a log v1 file: gzip-compressed when the name ends in ".gz", plain JSON Lines
// otherwise. The bytes go to a temporary file in the same folder, which close() renames over
// `path` (STYLE.md rule 10): a writer destroyed without close() - a crash, an exception -
// leaves any earlier file at `path` untouched and removes the temporary.
//
// The writer checks what the reader checks (records refer to header lidars/cameras, scans
// have `count` ranges, time never goes backwards), so a log it writes always reads back.
class LogWriter {
 public:
  LogWriter(const std::filesystem::path& path, LogHeader header);
  ~LogWriter();
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  void write(const LogRecord& record);
  // Flushes, syncs and renames the file into place. Further writes are errors.
  void close();
  [[nodiscard]] const LogHeader& header() const { return header_; }

 private:
  AtomicStream out_;
  LogHeader header_;
  double last_t_s_ = -std::numeric_limits<double>::infinity();
};

}  // namespace floorcue
