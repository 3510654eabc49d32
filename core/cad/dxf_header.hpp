#pragma once

#include <filesystem>
#include <optional>

namespace floorcue {

// The $INSUNITS header variable of an ASCII DXF file, or nullopt when the file has none (or is a
// binary DXF). GDAL 3.6, the Debian bookworm version, reads the DXF header but does not pass its
// variables on, so this one value is looked up directly: a scan of the HEADER section's
// group-code/value line pairs for "9 $INSUNITS" and the value that follows it. The geometry is
// read by GDAL only. floorcue::Error when the file cannot be read.
[[nodiscard]] std::optional<int> read_dxf_insunits(const std::filesystem::path& path);

}  // namespace floorcue
