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

std::optional<int> read_dxf_insunits(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open the drawing", {path.string()});
  std::string code;
  std::string value;
  bool in_header = false;
  bool next_is_insunits = false;
  // The HEADER section is the first one and small; stop at its end.
  while (std::getline(in, code) && std::getline(in, value)) {
    const std::string c = trimmed(code);
    const std::string v = trimmed(value);
    if (c == "0" && v == "ENDSEC" && in_header) return std::nullopt;
    if (c == "0" && v != "SECTION" && !in_header) return std::nullopt;  // no header first
    if (c == "2" && v == "HEADER") in_header = true;
    if (!in_header) continue;
    if (next_is_insunits) {
      try {
        return std::stoi(v);
      } catch (const std::exception&) {
        return std::nullopt;
      }
    }
    next_is_insunits = c == "9" && v == "$INSUNITS";
  }
  return std::nullopt;
}

}  // namespace floorcue
