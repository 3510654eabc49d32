#include "core/log/log_reader.hpp"

#include <zlib.h>

#include <cstring>

#include "core/common/error.hpp"
#include "core/log/log_parse.hpp"

namespace floorcue {

struct LogReader::Gz {
  gzFile file = nullptr;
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

bool LogReader::read_line() {
  line_.clear();
  char buffer[1 << 16];
  bool any = false;
  while (gzgets(gz_->file, buffer, sizeof(buffer)) != nullptr) {
    any = true;
    const size_t n = std::strlen(buffer);
    line_.append(buffer, n);
    if (n > 0 && buffer[n - 1] == '\n') break;
  }
  int err = Z_OK;
  const char* message = gzerror(gz_->file, &err);
  if (err != Z_OK && err != Z_STREAM_END) {
    throw Error(std::string("cannot read log: ") + message + " (truncated or corrupt compressed file?)",
                SourceLocation{file_, line_number_ + 1});
  }
  if (!any) return false;
  ++line_number_;
  if (!line_.empty() && line_.back() == '\n') line_.pop_back();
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
