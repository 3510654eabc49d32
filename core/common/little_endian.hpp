#pragma once

#include <cstdint>
#include <vector>

namespace floorcue {

// The low `bytes` bytes of `v`, least significant first (the visibility map's stored records).
inline void store_le(std::vector<uint8_t>& out, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<uint8_t>(v >> (8 * i)));
}

// The `bytes`-byte little-endian number at `p` (at most 8 bytes).
[[nodiscard]] inline uint64_t load_le(const uint8_t* p, int bytes) {
  uint64_t v = 0;
  for (int i = 0; i < bytes; ++i) v |= static_cast<uint64_t>(p[i]) << (8 * i);
  return v;
}

}  // namespace floorcue
