#pragma once

#include <filesystem>
#include <string_view>

namespace floorcue {

// Replaces `path` with `content` atomically (STYLE.md rule 10): the bytes go to a temporary
// file in the same folder, are flushed to disk, and the temporary is renamed over `path`.
// On any failure the old file is untouched and floorcue::Error names the file.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

// Reads a whole file; floorcue::Error names the file when it cannot be read.
[[nodiscard]] std::string read_file(const std::filesystem::path& path);

}  // namespace floorcue
