#pragma once

#include <filesystem>
#include <string_view>

namespace floorcue {

// The temporary file behind both atomic write primitives (write_file_atomic, AtomicStream;
// STYLE.md rule 10): created next to `target` so that the final rename stays in one file
// system, written with short writes retried, then synced and renamed over `target` with the
// folder synced too. Destroyed before commit(), it removes the temporary. Every failure throws
// floorcue::Error naming `target`. The test-only fault seam (write_faults.hpp) acts here.
class TempFile {
 public:
  explicit TempFile(std::filesystem::path target);
  ~TempFile();
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  void write(std::string_view bytes);
  // fsync, close, rename over the target, fsync the folder.
  void commit();

  [[nodiscard]] const std::filesystem::path& target() const { return target_; }

 private:
  [[noreturn]] void fail(const char* what, int error_number);
  void close_and_remove();

  std::filesystem::path target_;
  std::filesystem::path temp_;
  int fd_ = -1;
  std::size_t written_ = 0;
  bool committed_ = false;
};

}  // namespace floorcue
