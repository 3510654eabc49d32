#include "core/cad/dxf_header.hpp"

#include <fstream>
#include <string>

#include "core/common/error.hpp"

namespace floorcue {

namespace {

std::string trimmed(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

}  // namespace

std::optional<std::string> read_dxf_header_value(const std::filesystem::path& path, const std::string& variable) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open the drawing", {path.string()});
  std::string code;
  std::string value;
  bool in_header = false;
  bool next_is_value = false;
  // The HEADER section is the first one and small; stop at its end.
  while (std::getline(in, code) && std::getline(in, value)) {
    const std::string c = trimmed(code);
    const std::string v = trimmed(value);
    if (c == "0" && v == "ENDSEC" && in_header) return std::nullopt;
    if (c == "0" && v != "SECTION" && !in_header) return std::nullopt;  // no header first
    if (c == "2" && v == "HEADER") in_header = true;
    if (!in_header) continue;
    if (next_is_value) return v;
    next_is_value = c == "9" && v == variable;
  }
  return std::nullopt;
}

std::optional<int> read_dxf_insunits(const std::filesystem::path& path) {
  const std::optional<std::string> v = read_dxf_header_value(path, "$INSUNITS");
  if (!v) return std::nullopt;
  try {
    return std::stoi(*v);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

bool dxf_text_is_utf8(const std::filesystem::path& path) {
  const std::optional<std::string> version = read_dxf_header_value(path, "$ACADVER");
  // "AC1021" and later compare greater as strings: same length, digits.
  return version && version->size() == 6 && version->rfind("AC", 0) == 0 && *version >= "AC1021";
}

}  // namespace floorcue
