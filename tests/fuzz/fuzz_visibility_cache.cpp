// Fuzz target: the visibility cache reader (core/visibility/visibility_cache.hpp).
//
// The file ends in a CRC-32 and carries its own size, so nearly every mutation stops at those
// two checks. Each input is therefore read twice: as it is (magic, size and checksum checks),
// and with its size field and checksum repaired, which takes it to the field-by-field checks
// behind them (VisibilityMap::from_layout).
#include <zlib.h>

#include <cstdint>
#include <cstring>

#include "core/map/native_format.hpp"
#include "core/visibility/visibility_cache.hpp"
#include "tests/fuzz/support.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  using namespace floorcue;
  // A seed: the cache of the small tiny test map, at two bin counts.
  std::vector<std::string> seeds;
  const SemanticMap map = load_semantic_map(fuzz::source_dir() / "tests/data/render/tiny/tiny.floorcue.json");
  for (const int bins : {8, 36}) {
    VisibilityConfig config;
    config.bins = bins;
    config.threads = 1;
    seeds.push_back(serialize_visibility(build_all_levels(map, config)));
  }
  fuzz::write_seeds_if_asked(seeds);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace floorcue;
  const std::string_view raw = fuzz::as_text(data, size);
  fuzz::expect_clean([&] { (void)parse_visibility(raw, "fuzz.visibility"); });

  constexpr size_t kSizeAt = 12;  // after the magic and the version
  if (size < kSizeAt + 8 + 4) return 0;
  std::string repaired(raw);
  const uint64_t file_size = size;
  std::memcpy(repaired.data() + kSizeAt, &file_size, sizeof file_size);  // little-endian host
  const auto* bytes = reinterpret_cast<const Bytef*>(repaired.data());
  const uint32_t crc = static_cast<uint32_t>(crc32(crc32(0L, Z_NULL, 0), bytes, static_cast<uInt>(size - 4)));
  std::memcpy(repaired.data() + size - 4, &crc, sizeof crc);
  fuzz::expect_clean([&] { (void)parse_visibility(repaired, "fuzz.visibility"); });
  return 0;
}
