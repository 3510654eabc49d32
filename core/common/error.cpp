#include "core/common/error.hpp"

namespace floorcue {

std::string SourceLocation::to_string() const {
  std::string out = file;
  if (line > 0) {
    out += (out.empty() ? "line " : ":") + std::to_string(line);
    if (column > 0) out += ":" + std::to_string(column);
  }
  if (!pointer.empty()) out += (out.empty() ? "" : ": ") + pointer;
  return out;
}

namespace {
std::string compose(const std::string& message, const SourceLocation& where) {
  const std::string place = where.to_string();
  return place.empty() ? message : place + ": " + message;
}
}  // namespace

Error::Error(std::string message, SourceLocation where)
    : std::runtime_error(compose(message, where)), message_(std::move(message)), where_(std::move(where)) {}

}  // namespace floorcue
