#include "core/visibility/visibility_cache.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <functional>
#include <string_view>

#include <zlib.h>

#include "core/common/atomic_write.hpp"
#include "core/log/atomic_stream.hpp"
#include "core/common/error.hpp"
#include "core/visibility/content_hash.hpp"

namespace floorcue {

namespace {

constexpr char kMagic[8] = {'F', 'C', 'V', 'I', 'S', 'M', 'A', 'P'};
constexpr size_t kPrefixBytes = 8 + 4 + 8;  // magic, version, file size
constexpr size_t kChecksumBytes = 4;

// Little-endian fields, handed to `sink` in chunks with a running CRC-32 and byte count, so
// a cache file is streamed to disk instead of first being assembled in memory.
using Sink = std::function<void(std::string_view)>;

class Writer {
 public:
  explicit Writer(Sink sink) : sink_(std::move(sink)) { buf_.reserve(kChunk); }
  void u32(uint32_t v) { le(v, 4); }
  void u64(uint64_t v) { le(v, 8); }
  void i32(int v) { u32(static_cast<uint32_t>(v)); }
  void f64(double v) { u64(std::bit_cast<uint64_t>(v)); }
  void bytes(const void* p, size_t n) {
    const auto* c = static_cast<const char*>(p);
    while (n > 0) {
      const size_t k = std::min(n, kChunk - buf_.size());
      buf_.append(c, k);
      c += k;
      n -= k;
      if (buf_.size() == kChunk) flush();
    }
  }
  void str(const std::string& s) {
    u32(static_cast<uint32_t>(s.size()));
    bytes(s.data(), s.size());
  }
  [[nodiscard]] uint64_t size() const { return written_ + buf_.size(); }
  // CRC-32 of everything written so far (handed to the sink first).
  [[nodiscard]] uint32_t crc() {
    flush();
    return static_cast<uint32_t>(crc_);
  }

 private:
  static constexpr size_t kChunk = size_t{1} << 16;
  void le(uint64_t v, int n) {
    char b[8];
    for (int i = 0; i < n; ++i) b[i] = static_cast<char>(static_cast<uint8_t>(v >> (8 * i)));
    bytes(b, static_cast<size_t>(n));
  }
  void flush() {
    if (buf_.empty()) return;
    crc_ = crc32(crc_, reinterpret_cast<const Bytef*>(buf_.data()), static_cast<uInt>(buf_.size()));
    sink_(buf_);
    written_ += buf_.size();
    buf_.clear();
  }
  Sink sink_;
  std::string buf_;
  uint64_t written_ = 0;
  uLong crc_ = crc32(0L, Z_NULL, 0);
};

class Reader {
 public:
  explicit Reader(std::string_view bytes) : bytes_(bytes) {}
  uint32_t u32() { return static_cast<uint32_t>(le(4)); }
  uint64_t u64() { return le(8); }
  int i32() { return static_cast<int>(u32()); }
  double f64() { return std::bit_cast<double>(u64()); }
  std::string_view take(uint64_t n, const char* what) {
    if (n > bytes_.size() - pos_) throw Error(std::string("corrupt: ") + what + " runs past the end of the file");
    const std::string_view s = bytes_.substr(pos_, static_cast<size_t>(n));
    pos_ += static_cast<size_t>(n);
    return s;
  }
  // A count of items of `item_bytes` each that must fit in what is left.
  size_t count(const char* what, size_t item_bytes) {
    const uint64_t n = u32();
    if (n * item_bytes > bytes_.size() - pos_) throw Error(std::string("corrupt: ") + what + " count is too large");
    return static_cast<size_t>(n);
  }
  [[nodiscard]] size_t pos() const { return pos_; }
  [[nodiscard]] size_t left() const { return bytes_.size() - pos_; }

 private:
  uint64_t le(int n) {
    const std::string_view s = take(static_cast<uint64_t>(n), "a field");
    uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= static_cast<uint64_t>(static_cast<uint8_t>(s[static_cast<size_t>(i)])) << (8 * i);
    return v;
  }
  std::string_view bytes_;
  size_t pos_ = 0;
};

uint32_t crc_of(std::string_view bytes) {
  uLong crc = crc32(0L, Z_NULL, 0);
  const auto* p = reinterpret_cast<const Bytef*>(bytes.data());
  size_t left = bytes.size();
  while (left > 0) {
    const auto n = static_cast<uInt>(std::min<size_t>(left, 1U << 30));
    crc = crc32(crc, p, n);
    p += n;
    left -= n;
  }
  return static_cast<uint32_t>(crc);
}

void write_level(Writer& w, const VisibilityMap& vis) {
  const VisibilityMap::Layout l = vis.layout();
  w.str(l.level_id);
  w.u32(static_cast<uint32_t>(l.bins));
  w.f64(l.max_range_m);
  w.i32(l.width);
  w.i32(l.height);
  w.f64(l.resolution);
  w.f64(l.origin.x());
  w.f64(l.origin.y());
  w.u32(static_cast<uint32_t>(l.slots.slot_of_class.size()));
  for (int s : l.slots.slot_of_class) w.i32(s);
  w.u64(l.grid_hash);
  w.u64(l.classes_hash);
  w.u64(l.objects_hash);
  w.u32(static_cast<uint32_t>(l.footprints.size()));
  for (const Footprint& f : l.footprints) {
    for (int v : {f.slot, f.box.col_min, f.box.row_min, f.box.col_max, f.box.row_max}) w.i32(v);
  }
  w.u32(static_cast<uint32_t>(l.bands.size()));
  for (const auto& b : l.bands) {
    w.u64(b.size());
    w.bytes(b.data(), b.size());
  }
  if constexpr (std::endian::native == std::endian::little) {
    w.bytes(l.offsets.data(), l.offsets.size() * sizeof(uint32_t));
  } else {
    for (uint32_t o : l.offsets) w.u32(o);
  }
}

// The whole file: magic, version, size, levels, CRC-32 of all before it. The size is known
// only after writing, so a first pass counts (one level's layout copy at a time either way).
void write_cache(const std::vector<VisibilityMap>& levels, const Sink& sink) {
  const auto write_all = [&](Writer& w, uint64_t size) {
    w.bytes(kMagic, 8);
    w.u32(kVisibilityCacheVersion);
    w.u64(size);
    w.u32(static_cast<uint32_t>(levels.size()));
    for (const VisibilityMap& v : levels) write_level(w, v);
  };
  Writer count([](std::string_view) {});
  write_all(count, 0);
  Writer w(sink);
  write_all(w, count.size() + kChecksumBytes);
  const uint32_t crc = w.crc();
  char b[4];
  for (int i = 0; i < 4; ++i) b[i] = static_cast<char>(static_cast<uint8_t>(crc >> (8 * i)));
  sink(std::string_view(b, 4));
}

ClassSlots read_slots(Reader& r) {
  ClassSlots s;
  s.slot_of_class.resize(r.count("class", 4));
  for (int& slot : s.slot_of_class) {
    slot = r.i32();
    if (slot < -1 || slot >= ClassSlots::kMaxSlots) throw Error("corrupt: class slot out of range");
    if (slot >= 0) s.class_of_slot.push_back(static_cast<int>(&slot - s.slot_of_class.data()));
  }
  return s;
}

VisibilityMap read_level(Reader& r) {
  VisibilityMap::Layout l;
  l.level_id = std::string(r.take(r.count("level id", 1), "level id"));
  l.bins = static_cast<int>(r.u32());
  l.max_range_m = r.f64();
  l.width = r.i32();
  l.height = r.i32();
  l.resolution = r.f64();
  l.origin = {r.f64(), r.f64()};
  if (l.width <= 0 || l.height <= 0) throw Error("corrupt: grid size " + std::to_string(l.width) + " x " + std::to_string(l.height));
  l.slots = read_slots(r);
  l.grid_hash = r.u64();
  l.classes_hash = r.u64();
  l.objects_hash = r.u64();
  l.footprints.resize(r.count("footprint", 20));
  for (Footprint& f : l.footprints) f = {r.i32(), {r.i32(), r.i32(), r.i32(), r.i32()}};
  l.bands.resize(r.count("band", 8));
  for (auto& b : l.bands) {
    const std::string_view s = r.take(r.u64(), "a band");
    b.assign(s.begin(), s.end());
  }
  const uint64_t cells = static_cast<uint64_t>(l.width) * static_cast<uint64_t>(l.height);
  if (cells > r.left() / 4) throw Error("corrupt: the cell offsets run past the end of the file");
  const std::string_view offsets = r.take(cells * 4, "the cell offsets");
  l.offsets.resize(static_cast<size_t>(cells));
  for (size_t i = 0; i < l.offsets.size(); ++i) {
    uint32_t o = 0;
    for (int b = 0; b < 4; ++b) o |= static_cast<uint32_t>(static_cast<uint8_t>(offsets[4 * i + static_cast<size_t>(b)])) << (8 * b);
    l.offsets[i] = o;
  }
  return VisibilityMap::from_layout(std::move(l));
}

std::vector<VisibilityMap> parse_checked(std::string_view bytes) {
  const size_t magic_bytes = std::min(bytes.size(), sizeof kMagic);
  if (magic_bytes > 0 && std::memcmp(bytes.data(), kMagic, magic_bytes) != 0) {
    throw Error("is not a floorcue visibility cache (no FCVISMAP magic)");
  }
  if (bytes.size() < kPrefixBytes) throw Error("truncated: " + std::to_string(bytes.size()) + " bytes, not even a header");
  Reader head(bytes.substr(8));
  const uint32_t version = head.u32();
  const uint64_t size = head.u64();
  if (bytes.size() < size) {
    throw Error("truncated: the file has " + std::to_string(bytes.size()) + " bytes, its header says " +
                std::to_string(size));
  }
  if (bytes.size() > size || size < kPrefixBytes + kChecksumBytes) {
    throw Error("corrupt: the file has " + std::to_string(bytes.size()) + " bytes, its header says " +
                std::to_string(size));
  }
  const std::string_view body = bytes.substr(0, bytes.size() - kChecksumBytes);
  Reader tail(bytes.substr(body.size()));
  if (crc_of(body) != tail.u32()) throw Error("corrupt: checksum mismatch (the file was damaged)");
  if (version != kVisibilityCacheVersion) {
    throw Error("unsupported cache version " + std::to_string(version) + " (this floorcue reads version " +
                std::to_string(kVisibilityCacheVersion) + "; rebuild it with `floorcue visibility build`)");
  }
  Reader r(body.substr(kPrefixBytes));
  std::vector<VisibilityMap> levels(r.count("level", 1));
  for (VisibilityMap& v : levels) v = read_level(r);
  if (r.pos() != body.size() - kPrefixBytes) throw Error("corrupt: bytes left over after the last level");
  return levels;
}

}  // namespace

std::string serialize_visibility(const std::vector<VisibilityMap>& levels) {
  std::string out;
  write_cache(levels, [&out](std::string_view bytes) { out.append(bytes); });
  return out;
}

std::vector<VisibilityMap> parse_visibility(std::string_view bytes, const std::string& file) {
  try {
    return parse_checked(bytes);
  } catch (const Error& e) {
    throw Error("visibility cache " + e.message(), {file});  // "visibility cache truncated: ..."
  }
}

void save_visibility_cache(const std::filesystem::path& file, const std::vector<VisibilityMap>& levels) {
  // Streamed: a map of several MB is not held a second time as the file's bytes.
  AtomicStream out(file, false);
  write_cache(levels, [&out](std::string_view bytes) { out.write(bytes); });
  out.commit();
}

std::vector<VisibilityMap> load_visibility_cache(const std::filesystem::path& file) {
  return parse_visibility(read_file(file), file.string());
}

}  // namespace floorcue
