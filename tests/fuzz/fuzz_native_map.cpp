// Fuzz target: the native map loader (core/map/native_format.hpp), JSON text to SemanticMap.
// Property checked beyond "no crash": a map that loads is written in canonical form, and that
// form loads again to the same canonical text (save is a fixed point of load).
#include <cstdint>

#include "core/map/native_format.hpp"
#include "tests/fuzz/support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace floorcue;
  const std::filesystem::path file = "fuzz.floorcue.json";
  LoadOptions options;
  options.load_images = false;  // image paths in fuzzed text must not read arbitrary files
  std::string canonical;
  try {
    canonical = to_canonical_text(parse_semantic_map(fuzz::as_text(data, size), file, options));
  } catch (const Error&) {
    return 0;
  }
  std::string again;
  try {
    again = to_canonical_text(parse_semantic_map(canonical, file, options));
  } catch (const Error& e) {
    fuzz::property_failed(std::string("canonical text of a loaded map does not load: ") + e.what());
  }
  if (again != canonical) fuzz::property_failed("canonical text changes when loaded and saved again");
  return 0;
}
