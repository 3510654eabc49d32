#pragma once

#include <stdexcept>
#include <string>

namespace floorcue {

// Where in a user's file something is: any part may be unknown (empty / 0).
struct SourceLocation {
  std::string file;
  int line = 0;         // 1-based; 0 = unknown
  int column = 0;       // 1-based; 0 = unknown
  std::string pointer;  // RFC 6901 JSON pointer into the file, "" = unknown or whole file

  // "file:line:column: pointer" with the unknown parts left out; "" when all unknown.
  [[nodiscard]] std::string to_string() const;
};

// The one error type for I/O, parsing and validation (STYLE.md rule 5).
// what() is a single line: "<location>: <message>".
class Error : public std::runtime_error {
 public:
  explicit Error(std::string message, SourceLocation where = {});

  [[nodiscard]] const std::string& message() const { return message_; }
  [[nodiscard]] const SourceLocation& where() const { return where_; }

 private:
  std::string message_;
  SourceLocation where_;
};

}  // namespace floorcue
