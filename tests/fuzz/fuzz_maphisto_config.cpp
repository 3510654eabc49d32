// Fuzz target: the MAPhisto importer's floor.config reader (core/map/maphisto.hpp). The input
// replaces floor.config in a folder that also holds a valid floor plan, its YAML and a roomseg
// image (maphisto_fixture.hpp), so a config that names them reaches the room and object code.
#include <cstdint>
#include <fstream>

#include "core/common/atomic_write.hpp"
#include "core/map/maphisto.hpp"
#include "core/map/native_format.hpp"
#include "tests/fuzz/maphisto_fixture.hpp"
#include "tests/fuzz/support.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  using namespace floorcue;
  fuzz::write_seeds_if_asked({read_file(fuzz::maphisto_folder() / kMaphistoConfigName)});
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace floorcue;
  const std::filesystem::path& folder = fuzz::maphisto_folder();
  {
    std::ofstream out(folder / kMaphistoConfigName, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  fuzz::expect_clean([&] {
    const MaphistoImport imported = import_maphisto(folder);
    (void)to_canonical_text(imported.map);
  });
  return 0;
}
