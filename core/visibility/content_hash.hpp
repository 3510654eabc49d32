#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "core/map/semantic_map.hpp"
#include "core/visibility/visibility_map.hpp"

namespace floorcue {

// A 64-bit streaming hash (multiply-xorshift over 8-byte words). Not cryptographic: it tells a
// cache built from other map content apart, it does not defend against forgery.
class ContentHasher {
 public:
  void add_bytes(const void* data, size_t size);
  void add_u64(uint64_t v);
  void add_i64(int64_t v) { add_u64(static_cast<uint64_t>(v)); }
  void add_double(double v);  // by bit pattern (-0.0 and 0.0 differ)
  void add_string(std::string_view s);
  [[nodiscard]] uint64_t value() const;

 private:
  uint64_t state_ = 0x9E3779B97F4A7C15ULL;
  uint64_t length_ = 0;
};

// What a visibility map depends on, hashed so that exactly the changes that can alter it
// change the hash:
// - grid: width, height, resolution, origin and each cell's state (free / occupied / unknown;
//   raw occupancy values that classify the same give the same hash);
// - classes: the number of classes and each class's name and dynamic flag, in order (colours
//   and confidence thresholds do not matter to visibility);
// - objects: the footprints of objects of modelled classes (a rectangle moved within the same
//   cells gives the same hash; ids and room membership do not matter).
[[nodiscard]] uint64_t grid_content_hash(const OccupancyGrid& grid);
[[nodiscard]] uint64_t classes_content_hash(const SemanticMap& map);
[[nodiscard]] uint64_t footprints_content_hash(const std::vector<Footprint>& sorted_footprints);

// The footprints of `objects` whose class is modelled, sorted.
[[nodiscard]] std::vector<Footprint> footprints_of(const SemanticMap& map, const std::vector<Object>& objects,
                                                   const OccupancyGrid& grid, const ClassSlots& slots);

}  // namespace floorcue
