#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace floorcue {

// The text of a JSON Schema compiled into the binary from schemas/ ("" when unknown).
[[nodiscard]] std::string_view embedded_schema(std::string_view file_name);

struct SchemaViolation {
  std::string pointer;  // RFC 6901 pointer to the offending value ("" = document root)
  std::string message;  // what was expected
};

// Validates `doc` against schemas/<schema_file_name> (draft-07, via valijson). Returns every
// violation, most specific first; empty when the document is valid.
[[nodiscard]] std::vector<SchemaViolation> schema_violations(const nlohmann::ordered_json& doc,
                                                             std::string_view schema_file_name);

// Throws floorcue::Error for the first violation, naming file, line and JSON pointer.
void require_schema(const nlohmann::ordered_json& doc, std::string_view schema_file_name,
                    const std::string& file, std::string_view text);

}  // namespace floorcue
