#pragma once

#include <filesystem>

// A MAPhisto folder for the MAPhisto fuzz targets: tests/data/editor/small-office (120 x 80
// cells, rooms and objects) exported by floorcue into this process's fuzz folder once.
namespace floorcue::fuzz {

[[nodiscard]] const std::filesystem::path& maphisto_folder();

}  // namespace floorcue::fuzz
