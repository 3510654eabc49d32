#include "core/log/atomic_stream.hpp"

#include <zlib.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/common/error.hpp"
#include "core/common/temp_file.hpp"

namespace floorcue {

struct AtomicStream::State {
  State(const std::filesystem::path& path, bool gzip_bytes, size_t buffer_size)
      : file(path), gzip(gzip_bytes), buffer_bytes(std::max<size_t>(buffer_size, 1)) {}
  ~State() {
    if (z_open) deflateEnd(&z);
  }
  State(const State&) = delete;
  State& operator=(const State&) = delete;

  // Runs deflate over the pending input with `flush`, writing out each full output buffer.
  void deflate_out(int flush) {
    int rc = Z_OK;
    do {
      rc = deflate(&z, flush);
      if (rc == Z_STREAM_ERROR) throw Error("gzip compression failed", {file.target().string()});
      if (z.avail_out == 0 || rc == Z_STREAM_END) {
        const size_t n = compressed.size() - z.avail_out;
        file.write(std::string_view(reinterpret_cast<const char*>(compressed.data()), n));
        z.next_out = compressed.data();
        z.avail_out = static_cast<uInt>(compressed.size());
      }
    } while (flush == Z_FINISH ? rc != Z_STREAM_END : z.avail_in > 0);
  }

  TempFile file;
  bool gzip;
  size_t buffer_bytes;
  std::string plain;              // bytes not yet written (plain files)
  std::vector<Bytef> compressed;  // deflate's output space (gzip files)
  z_stream z{};
  bool z_open = false;
  bool closed = false;
  bool committed = false;
};

AtomicStream::AtomicStream(const std::filesystem::path& path, bool gzip, size_t buffer_bytes)
    : state_(std::make_unique<State>(path, gzip, buffer_bytes)), path_(path) {
  if (!gzip) {
    state_->plain.reserve(state_->buffer_bytes);
    return;
  }
  // Window 15 + 16: a gzip wrapper (header with mtime 0, so the same bytes give the same file).
  // Level 1 (deflate's fast match search): on a simulated log the default level 6 spent 12x the
  // time for files 17 % smaller, and was 45 % of `floorcue simulate`'s time.
  if (deflateInit2(&state_->z, Z_BEST_SPEED, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
    throw Error("cannot start gzip compression", {path_.string()});
  }
  state_->z_open = true;
  state_->compressed.resize(state_->buffer_bytes);
  state_->z.next_out = state_->compressed.data();
  state_->z.avail_out = static_cast<uInt>(state_->compressed.size());
}

AtomicStream::~AtomicStream() = default;

bool AtomicStream::committed() const { return state_->committed; }

void AtomicStream::write(std::string_view bytes) {
  State& s = *state_;
  if (s.closed) throw Error("file already closed", {path_.string()});
  if (!s.gzip) {
    s.plain.append(bytes);
    if (s.plain.size() >= s.buffer_bytes) {
      s.file.write(s.plain);
      s.plain.clear();
    }
    return;
  }
  while (!bytes.empty()) {
    const auto chunk = static_cast<uInt>(std::min<size_t>(bytes.size(), 1U << 30));
    s.z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
    s.z.avail_in = chunk;
    s.deflate_out(Z_NO_FLUSH);
    bytes.remove_prefix(chunk);
  }
}

void AtomicStream::commit() {
  State& s = *state_;
  if (s.closed) throw Error("file already closed", {path_.string()});
  s.closed = true;
  if (s.gzip) {
    s.z.avail_in = 0;
    s.deflate_out(Z_FINISH);
  } else if (!s.plain.empty()) {
    s.file.write(s.plain);
    s.plain.clear();
  }
  s.file.commit();
  s.committed = true;
}

}  // namespace floorcue
