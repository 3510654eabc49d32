#include "core/common/atomic_write.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "core/common/error.hpp"

namespace floorcue {

namespace {

std::string errno_text() { return std::strerror(errno); }

// Writes all bytes or fails; short writes are retried.
bool write_all(int fd, std::string_view content) {
  const char* p = content.data();
  size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  return true;
}

}  // namespace

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  std::random_device rd;
  const std::filesystem::path tmp =
      dir / ("." + path.filename().string() + ".tmp" + std::to_string(rd() % 1000000));
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw Error("cannot create temporary file: " + errno_text(), {path.string()});
  const bool ok = write_all(fd, content) && ::fsync(fd) == 0;
  const std::string why = ok ? "" : errno_text();
  if (::close(fd) != 0 || !ok) {
    ::unlink(tmp.c_str());
    throw Error("cannot write: " + (why.empty() ? errno_text() : why), {path.string()});
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string rename_why = errno_text();
    ::unlink(tmp.c_str());
    throw Error("cannot replace file: " + rename_why, {path.string()});
  }
  // Make the rename itself durable.
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

std::string read_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw Error("is a folder, expected a file", {path.string()});
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open file: " + errno_text(), {path.string()});
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw Error("cannot read file", {path.string()});
  return ss.str();
}

}  // namespace floorcue
