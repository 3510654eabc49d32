// Fuzz target: the TUM trajectory reader (core/log/tum_trajectory.hpp).
#include <cstdint>

#include "core/log/tum_trajectory.hpp"
#include "tests/fuzz/support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace floorcue;
  const std::filesystem::path path = fuzz::write_file("trajectory.tum", fuzz::as_text(data, size));
  fuzz::expect_clean([&] { (void)read_tum(path); });
  return 0;
}
