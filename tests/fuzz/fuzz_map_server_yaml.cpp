// Fuzz target: the map_server YAML reader (core/map/map_server.hpp) and, when the YAML names
// the floor plan image beside it, the image loading with the parameters read.
#include <cstdint>

#include "core/common/atomic_write.hpp"
#include "core/map/map_server.hpp"
#include "tests/fuzz/support.hpp"

namespace {

const std::filesystem::path& image() {
  static const std::filesystem::path path = floorcue::fuzz::write_file(
      "plan.pgm",
      floorcue::read_file(floorcue::fuzz::source_dir() / "tests/data/editor/small-office/floor_plan.pgm"));
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)image();
  floorcue::fuzz::write_seeds_if_asked(
      {"image: plan.pgm\nmode: trinary\nresolution: 0.05\norigin: [-0.5, -0.5, 0.0]\nnegate: 0\n"
       "occupied_thresh: 0.65\nfree_thresh: 0.196\n",
       "{image: plan.pgm, resolution: 0.1, origin: [1, 2, 0], mode: scale, negate: 1}\n"});
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace floorcue;
  const std::filesystem::path yaml = fuzz::write_file("plan.yaml", fuzz::as_text(data, size));
  fuzz::expect_clean([&] {
    const MapServerParams params = load_map_server_yaml(yaml);
    // Only the fixture image: a fuzzed path could name any file, /dev/zero included.
    if (params.image == "plan.pgm") (void)load_occupancy_grid(image(), params);
  });
  return 0;
}
