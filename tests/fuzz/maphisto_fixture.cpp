#include "tests/fuzz/maphisto_fixture.hpp"

#include "core/map/maphisto.hpp"
#include "core/map/native_format.hpp"
#include "tests/fuzz/support.hpp"

namespace floorcue::fuzz {

const std::filesystem::path& maphisto_folder() {
  static const std::filesystem::path folder = [] {
    const std::filesystem::path dir = work_dir() / "maphisto";
    try {
      const SemanticMap map =
          load_semantic_map(source_dir() / "tests/data/editor/small-office/small-office.floorcue.json");
      (void)export_maphisto(map, 0, dir);
    } catch (const Error& e) {
      property_failed(std::string("cannot make the MAPhisto fixture: ") + e.what());
    }
    return dir;
  }();
  return folder;
}

}  // namespace floorcue::fuzz
