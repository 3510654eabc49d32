#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/common/error.hpp"

namespace floorcue {

enum class Severity { kInfo, kWarning, kError };

[[nodiscard]] const char* to_string(Severity severity);

// A finding about a map: lint results and import warnings are data, not errors
// (STYLE.md rule 5). Every field but `message` is optional.
struct Diagnostic {
  std::string rule;  // stable id, e.g. "FC101" or "IMPORT"
  Severity severity = Severity::kWarning;
  std::string message;
  SourceLocation where;      // file, line, JSON pointer
  std::optional<int> level;  // index of the level
  std::optional<int> room_id;
  std::optional<int> object_id;
  std::optional<double> x_m;  // world position the finding is about
  std::optional<double> y_m;
};

using Diagnostics = std::vector<Diagnostic>;

}  // namespace floorcue
