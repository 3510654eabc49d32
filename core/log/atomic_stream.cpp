#include "core/log/atomic_stream.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "core/common/error.hpp"

namespace floorcue {

struct AtomicStream::State {
  gzFile gz = nullptr;
  int sync_fd = -1;  // a duplicate of the descriptor, to fsync after gzclose closed the file
  std::string temp_path;
  bool committed = false;
  ~State() {
    if (gz != nullptr) gzclose(gz);
    if (sync_fd >= 0) ::close(sync_fd);
    if (!committed && !temp_path.empty()) ::unlink(temp_path.c_str());
  }
};

AtomicStream::AtomicStream(const std::filesystem::path& path, bool gzip)
    : state_(std::make_unique<State>()), path_(path) {
  const std::filesystem::path folder = path_.has_parent_path() ? path_.parent_path() : ".";
  std::string temp = (folder / ("." + path_.filename().string() + ".tmp-XXXXXX")).string();
  const int fd = ::mkstemp(temp.data());
  if (fd < 0) throw Error("cannot create file: " + std::string(std::strerror(errno)), {path_.string()});
  state_->temp_path = temp;
  ::fchmod(fd, 0644);
  state_->sync_fd = ::dup(fd);
  // Mode "T" writes plain bytes through the same gz interface.
  state_->gz = gzdopen(fd, gzip ? "wb6" : "wT");
  if (state_->gz == nullptr || state_->sync_fd < 0) {
    if (state_->gz == nullptr) ::close(fd);
    throw Error("cannot create file", {path_.string()});
  }
  gzbuffer(state_->gz, 1 << 18);
}

AtomicStream::~AtomicStream() = default;

bool AtomicStream::committed() const { return state_->committed; }

void AtomicStream::write(std::string_view bytes) {
  if (state_->gz == nullptr) throw Error("file already closed", {path_.string()});
  while (!bytes.empty()) {
    const auto chunk = static_cast<unsigned>(std::min<size_t>(bytes.size(), 1U << 30));
    if (gzwrite(state_->gz, bytes.data(), chunk) != static_cast<int>(chunk)) {
      throw Error("cannot write (disk full?)", {path_.string()});
    }
    bytes.remove_prefix(chunk);
  }
}

void AtomicStream::commit() {
  if (state_->gz == nullptr) throw Error("file already closed", {path_.string()});
  const int rc = gzclose(state_->gz);
  state_->gz = nullptr;
  if (rc != Z_OK || ::fsync(state_->sync_fd) != 0) throw Error("cannot write file", {path_.string()});
  ::close(state_->sync_fd);
  state_->sync_fd = -1;
  if (std::rename(state_->temp_path.c_str(), path_.c_str()) != 0) {
    throw Error("cannot move file into place: " + std::string(std::strerror(errno)), {path_.string()});
  }
  state_->committed = true;
}

}  // namespace floorcue
