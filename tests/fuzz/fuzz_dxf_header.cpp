// Fuzz target: the DXF header scan for $INSUNITS (core/cad/dxf_header.hpp), the one part of
// CAD reading that is floorcue's own code (the geometry is GDAL's).
#include <cstdint>

#include "core/cad/dxf_header.hpp"
#include "tests/fuzz/support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace floorcue;
  const std::filesystem::path path = fuzz::write_file("drawing.dxf", fuzz::as_text(data, size));
  fuzz::expect_clean([&] { (void)read_dxf_insunits(path); });
  return 0;
}
