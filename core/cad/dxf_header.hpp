#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace floorcue {

// The $INSUNITS header variable of an ASCII DXF file, or nullopt when the file has none (or is a
// binary DXF). GDAL 3.6, the Debian bookworm version, reads the DXF header but does not pass its
// variables on, so this one value is looked up directly: a scan of the HEADER section's
// group-code/value line pairs for "9 $INSUNITS" and the value that follows it. The geometry is
// read by GDAL only. floorcue::Error when the file cannot be read.
[[nodiscard]] std::optional<int> read_dxf_insunits(const std::filesystem::path& path);

// Any header variable's value the same way ("$ACADVER" -> "AC1024"); nullopt when absent.
[[nodiscard]] std::optional<std::string> read_dxf_header_value(const std::filesystem::path& path,
                                                               const std::string& variable);

// Whether the file's text is UTF-8: DXF R2007 and later ($ACADVER AC1021 and up) are always
// UTF-8, whatever their $DWGCODEPAGE says; older files are in the code page $DWGCODEPAGE names.
// GDAL 3.6 recodes every DXF from $DWGCODEPAGE ("Büro" in an R2010 file written with
// $DWGCODEPAGE ANSI_1252 came out as "BÃ¼ro"), so floorcue tells it (DXF_ENCODING).
[[nodiscard]] bool dxf_text_is_utf8(const std::filesystem::path& path);

}  // namespace floorcue
