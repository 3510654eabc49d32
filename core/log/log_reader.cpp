#include "core/log/log_reader.hpp"

#include <zlib.h>

#include <cstring>
#include <vector>

#include "core/common/error.hpp"
#include "core/log/log_parse.hpp"

namespace floorcue {

struct LogReader::Gz {
  gzFile file = nullptr;
  std::vector<char> buffer = std::vector<char>(size_t{1} << 18);
  size_t pos = 0;     // next unread byte of buffer
  size_t end = 0;     // bytes in buffer
  std::string error;  // a read error met after the bytes before it were buffered
  ~Gz() {
    if (file != nullptr) gzclose(file);
  }
};

LogReader::LogReader(const std::filesystem::path& path) : gz_(std::make_unique<Gz>()), file_(path.string()) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw Error("cannot read log: " + ec.message(), SourceLocation{file_});
  file_size_ = static_cast<double>(size);
  gz_->file = gzopen(file_.c_str(), "rb");
  if (gz_->file == nullptr) throw Error("cannot open log: " + std::string(std::strerror(errno)), SourceLocation{file_});
  gzbuffer(gz_->file, 1 << 18);
  do {
    if (!read_line()) throw Error("empty log: the header (line 1) is missing", SourceLocation{file_});
  } while (is_blank_line(line_));
  header_ = parse_log_header(line_, file_, line_number_);
}

LogReader::~LogReader() = default;

// Reads through a buffer of its own rather than gzgets, so that a NUL byte stays in the line
// (where the JSON parser names it) and an over-long line is refused before it is buffered.
bool LogReader::read_line() {
  line_.clear();
  Gz& gz = *gz_;
  bool any = false;
  while (true) {
    if (gz.pos == gz.end) {
      if (!gz.error.empty()) {
        throw Error("cannot read log: " + gz.error + " (truncated or corrupt compressed file?)",
                    SourceLocation{file_, line_number_ + 1});
      }
      const int n = gzread(gz.file, gz.buffer.data(), static_cast<unsigned>(gz.buffer.size()));
      int err = Z_OK;
      std::string message = gzerror(gz.file, &err);
      if (n < 0 || (err != Z_OK && err != Z_STREAM_END)) {
        // zlib starts its message with the path, which the location names already.
        if (message.rfind(file_ + ": ", 0) == 0) message = message.substr(file_.size() + 2);
        gz.error = message.empty() ? "read error" : message;
        if (n <= 0) continue;  // nothing before the error: report it now
      }
      if (n == 0) break;
      gz.pos = 0;
      gz.end = static_cast<size_t>(n);
    }
    any = true;
    const char* begin = gz.buffer.data() + gz.pos;
    const auto* newline = static_cast<const char*>(std::memchr(begin, '\n', gz.end - gz.pos));
    const size_t take = newline != nullptr ? static_cast<size_t>(newline - begin) : gz.end - gz.pos;
    if (line_.size() + take > kMaxLogLineBytes) {
      throw Error("line longer than " + std::to_string(kMaxLogLineBytes >> 20) +
                      " MiB, the longest the log reader accepts (a record is one JSON object of a few kB)",
                  SourceLocation{file_, line_number_ + 1});
    }
    line_.append(begin, take);
    gz.pos += take;
    if (newline != nullptr) {
      ++gz.pos;
      break;
    }
  }
  if (!any) return false;
  ++line_number_;
  return true;
}

std::optional<LogRecord> LogReader::next() {
  while (read_line()) {
    ParsedLine parsed = parse_log_record(line_, header_, file_, line_number_);
    if (parsed.t_s) {
      if (*parsed.t_s < last_t_s_) {
        throw Error("timestamps go backwards: t = " + std::to_string(*parsed.t_s) + " after t = " +
                        std::to_string(last_t_s_) + " on line " + std::to_string(last_t_line_),
                    SourceLocation{file_, line_number_, 0, "/t"});
      }
      last_t_s_ = *parsed.t_s;
      last_t_line_ = line_number_;
    }
    if (parsed.record) return std::move(parsed.record);
  }
  return std::nullopt;
}

double LogReader::progress() const {
  if (file_size_ <= 0.0) return 1.0;
  const auto offset = gzoffset(gz_->file);
  return offset < 0 ? 0.0 : std::min(1.0, static_cast<double>(offset) / file_size_);
}

}  // namespace floorcue
