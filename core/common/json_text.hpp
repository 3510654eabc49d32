#pragma once

#include <map>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "core/common/error.hpp"

namespace floorcue {

// Assigns j[key] to `out` when `j` has that key; an absent key keeps `out` (its default). For
// documents a schema has checked already, so the type is right.
template <typename T, typename Json>
void read_if_present(const Json& j, const char* key, T& out) {
  if (const auto it = j.find(key); it != j.end()) out = it->template get<T>();
}

// Deepest nesting of arrays and objects parse_json accepts (the formats need fewer than 10).
inline constexpr int kMaxJsonDepth = 256;

// Parses JSON text; a syntax error becomes floorcue::Error with file, line and column.
// Duplicate keys are an error too (nlohmann would silently keep the last one), and so are a
// number beyond double (1e400) and nesting deeper than kMaxJsonDepth.
[[nodiscard]] nlohmann::ordered_json parse_json(std::string_view text, const std::string& file);

// The floorcue::Error for an exception nlohmann threw while parsing `text`: a syntax error, or
// a number too large for a double (nlohmann's out_of_range 406, which is not a parse_error and
// names no place, so the number is looked up in `text`). "invalid JSON: <what>" at the line and
// column; `first_line` is the file line `text` starts on (for one line of a JSON-lines file).
[[nodiscard]] Error json_syntax_error(const nlohmann::json::exception& e, std::string_view text,
                                      const std::string& file, int first_line = 1);

// The first key that appears twice in one object of `text`: its JSON pointer and 1-based line
// (line 0 when there is none). Tolerates malformed text (stops there).
struct DuplicateKey {
  std::string pointer;
  int line = 0;
};
[[nodiscard]] DuplicateKey find_duplicate_key(std::string_view text);

// Maps every JSON pointer in `text` to the 1-based line where its value starts, so that
// findings about a parsed document can name the line. Tolerates malformed text (stops there).
class JsonLineIndex {
 public:
  JsonLineIndex() = default;
  explicit JsonLineIndex(std::string_view text);
  // Line of `pointer`, or of its nearest ancestor that is present; 0 when unknown.
  [[nodiscard]] int line_of(const std::string& pointer) const;

 private:
  std::map<std::string, int> lines_;
};

// Canonical, diff-friendly JSON text: 2-space indentation, keys in the order of the
// (ordered) document, arrays of scalars and arrays of such arrays on one line each,
// numbers in nlohmann's shortest round-trip form, a final newline.
[[nodiscard]] std::string dump_canonical(const nlohmann::ordered_json& doc);

// Rounds a value to `decimals` decimal places (the canonical form's fixed precision).
[[nodiscard]] double round_to(double value, int decimals);

// Appends a reference token to a JSON pointer, escaping '~' and '/' (RFC 6901).
[[nodiscard]] std::string json_pointer_append(const std::string& pointer, std::string_view token);
[[nodiscard]] std::string json_pointer_append(const std::string& pointer, size_t index);

}  // namespace floorcue
