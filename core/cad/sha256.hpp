#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace floorcue {

// SHA-256 (FIPS 180-4) of bytes, as 64 lowercase hex digits: the content hash the map keeps of
// the drawing it was imported from.
[[nodiscard]] std::string sha256_hex(std::string_view bytes);

// SHA-256 of a file's bytes; floorcue::Error names the file when it cannot be read.
[[nodiscard]] std::string sha256_file(const std::filesystem::path& path);

}  // namespace floorcue
