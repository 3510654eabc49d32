#include "core/visibility/content_hash.hpp"

#include <algorithm>
#include <bit>
#include <cstring>

namespace floorcue {

namespace {

constexpr uint64_t kMultiplier = 0xBF58476D1CE4E5B9ULL;

uint64_t mix(uint64_t x) {
  x ^= x >> 31;
  x *= kMultiplier;
  x ^= x >> 29;
  x *= 0x94D049BB133111EBULL;
  x ^= x >> 32;
  return x;
}

}  // namespace

void ContentHasher::add_bytes(const void* data, size_t size) {
  const auto* p = static_cast<const unsigned char*>(data);
  length_ += size;
  while (size >= 8) {
    uint64_t w = 0;
    std::memcpy(&w, p, 8);
    if constexpr (std::endian::native == std::endian::big) w = __builtin_bswap64(w);
    state_ = std::rotl((state_ ^ w) * kMultiplier, 27);
    p += 8;
    size -= 8;
  }
  uint64_t tail = 0;
  for (size_t i = 0; i < size; ++i) tail |= static_cast<uint64_t>(p[i]) << (8 * i);
  state_ = std::rotl((state_ ^ tail ^ (uint64_t{size} << 56)) * kMultiplier, 27);
}

void ContentHasher::add_u64(uint64_t v) {
  unsigned char b[8];
  for (int i = 0; i < 8; ++i) b[i] = static_cast<unsigned char>(v >> (8 * i));
  add_bytes(b, 8);
}

void ContentHasher::add_double(double v) { add_u64(std::bit_cast<uint64_t>(v)); }

void ContentHasher::add_string(std::string_view s) {
  add_u64(s.size());
  add_bytes(s.data(), s.size());
}

uint64_t ContentHasher::value() const { return mix(state_ ^ mix(length_)); }

uint64_t grid_content_hash(const OccupancyGrid& grid) {
  ContentHasher h;
  h.add_string("grid");
  h.add_i64(grid.width_px());
  h.add_i64(grid.height_px());
  h.add_double(grid.resolution_m_per_px());
  h.add_double(grid.origin_m().x());
  h.add_double(grid.origin_m().y());
  std::vector<uint8_t> states(4096);
  const std::vector<int8_t>& values = grid.values();
  for (size_t i = 0; i < values.size(); i += states.size()) {
    const size_t n = std::min(states.size(), values.size() - i);
    for (size_t j = 0; j < n; ++j) states[j] = static_cast<uint8_t>(OccupancyGrid::classify(values[i + j]));
    h.add_bytes(states.data(), n);
  }
  return h.value();
}

uint64_t classes_content_hash(const SemanticMap& map) {
  ContentHasher h;
  h.add_string("classes");
  h.add_u64(map.classes.size());
  for (const ObjectClass& c : map.classes) {
    h.add_string(c.name);
    h.add_u64(c.dynamic ? 1 : 0);
  }
  return h.value();
}

uint64_t footprints_content_hash(const std::vector<Footprint>& sorted_footprints) {
  ContentHasher h;
  h.add_string("footprints");
  h.add_u64(sorted_footprints.size());
  for (const Footprint& f : sorted_footprints) {
    h.add_i64(f.slot);
    h.add_i64(f.box.col_min);
    h.add_i64(f.box.row_min);
    h.add_i64(f.box.col_max);
    h.add_i64(f.box.row_max);
  }
  return h.value();
}

std::vector<Footprint> footprints_of(const SemanticMap& map, const std::vector<Object>& objects,
                                     const OccupancyGrid& grid, const ClassSlots& slots) {
  std::vector<Footprint> out;
  for (const Object& o : objects) {
    const int slot = slots.slot_of_name(map, o.class_name);
    if (slot < 0) continue;
    const GridBox box = footprint_cells(grid, o.rect);
    if (!box.empty()) out.push_back({slot, box});
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace floorcue
