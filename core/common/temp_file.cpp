#include "core/common/temp_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <string>

#include "core/common/error.hpp"
#include "core/common/write_faults_internal.hpp"

namespace floorcue {

namespace {

using testing::WriteFault;

[[noreturn]] void die_now() {
  std::raise(SIGKILL);
  _exit(137);  // not reached
}

// How many of `size` bytes the armed test fault lets through before failing or dying;
// `size` when no fault applies to this write.
size_t bytes_before_fault(size_t written, size_t size) {
  const testing::WriteFaultPlan* plan = armed_write_fault();
  if (plan == nullptr) return size;
  if (plan->fault != WriteFault::kFailAtByte && plan->fault != WriteFault::kKillAtByte) return size;
  if (written + size <= plan->byte) return size;
  return plan->byte > written ? plan->byte - written : 0;
}

bool armed(WriteFault fault) {
  const testing::WriteFaultPlan* plan = armed_write_fault();
  return plan != nullptr && plan->fault == fault;
}

}  // namespace

TempFile::TempFile(std::filesystem::path target) : target_(std::move(target)) {
  const std::filesystem::path folder = target_.has_parent_path() ? target_.parent_path() : ".";
  std::string temp = (folder / ("." + target_.filename().string() + ".tmp-XXXXXX")).string();
  fd_ = ::mkostemp(temp.data(), O_CLOEXEC);
  if (fd_ < 0) fail("cannot create a temporary file beside it", errno);
  temp_ = temp;
  ::fchmod(fd_, 0644);
}

TempFile::~TempFile() {
  if (!committed_) close_and_remove();
}

void TempFile::close_and_remove() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temp_.empty()) ::unlink(temp_.c_str());
  temp_.clear();
}

void TempFile::fail(const char* what, int error_number) {
  close_and_remove();
  throw Error(std::string(what) + ": " + std::strerror(error_number), {target_.string()});
}

void TempFile::write(std::string_view bytes) {
  if (fd_ < 0) throw Error("file already closed", {target_.string()});
  const size_t allowed = bytes_before_fault(written_, bytes.size());
  std::string_view left = bytes.substr(0, allowed);
  while (!left.empty()) {
    const ssize_t n = ::write(fd_, left.data(), left.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("cannot write", errno);
    }
    left.remove_prefix(static_cast<size_t>(n));
    written_ += static_cast<size_t>(n);
  }
  if (allowed < bytes.size()) {
    if (armed(WriteFault::kKillAtByte)) die_now();
    fail("cannot write", ENOSPC);
  }
}

void TempFile::commit() {
  if (fd_ < 0) throw Error("file already closed", {target_.string()});
  // A fault planned at the end of the file (byte == size) strikes here.
  if (bytes_before_fault(written_, 1) == 0) {
    if (armed(WriteFault::kKillAtByte)) die_now();
    fail("cannot write", ENOSPC);
  }
  if (armed(WriteFault::kFailFsync)) fail("cannot write", EIO);
  if (::fsync(fd_) != 0) fail("cannot write", errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail("cannot write", errno);
  const int rename_errno = armed(WriteFault::kFailRename) ? EXDEV : 0;
  if (rename_errno != 0 || std::rename(temp_.c_str(), target_.c_str()) != 0) {
    fail("cannot replace the file", rename_errno != 0 ? rename_errno : errno);
  }
  committed_ = true;
  if (armed(WriteFault::kKillAfterRename)) die_now();
  // Make the rename itself durable.
  const std::filesystem::path folder = target_.has_parent_path() ? target_.parent_path() : ".";
  const int dfd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

}  // namespace floorcue
