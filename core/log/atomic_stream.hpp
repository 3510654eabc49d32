#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string_view>

namespace floorcue {

// A file written as a stream and put in place atomically (STYLE.md rule 10): bytes go to a
// temporary file in the same folder; commit() flushes, syncs and renames it over `path`.
// Destroyed without commit() (a crash, an exception), it removes the temporary and leaves any
// earlier file at `path` untouched. With `gzip`, the bytes are gzip-compressed (zlib). Bytes
// reach the file in pieces of `buffer_bytes` (plain bytes, or compressed ones with gzip).
// Every failure - a write, the sync, the rename - throws floorcue::Error naming `path`.
class AtomicStream {
 public:
  static constexpr std::size_t kDefaultBufferBytes = std::size_t{1} << 18;

  AtomicStream(const std::filesystem::path& path, bool gzip, std::size_t buffer_bytes = kDefaultBufferBytes);
  ~AtomicStream();
  AtomicStream(const AtomicStream&) = delete;
  AtomicStream& operator=(const AtomicStream&) = delete;

  void write(std::string_view bytes);
  void commit();
  [[nodiscard]] bool committed() const;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  struct State;
  std::unique_ptr<State> state_;
  std::filesystem::path path_;
};

}  // namespace floorcue
