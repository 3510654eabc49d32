#include "cli/map_input.hpp"

#include <filesystem>

#include "core/map/native_format.hpp"

namespace floorcue::cli {

LoadedMap load_map_input(const std::string& path, bool load_images) {
  LoadedMap out;
  // MAPhisto folders are handled once the importer lands (core/map/maphisto.hpp).
  out.map = load_semantic_map(path, {.load_images = load_images});
  return out;
}

void print_import_warnings(const LoadedMap& loaded, std::ostream& out) {
  for (const Diagnostic& d : loaded.import_warnings) {
    out << "warning: " << (d.where.to_string().empty() ? "" : d.where.to_string() + ": ") << d.message << "\n";
  }
}

}  // namespace floorcue::cli
