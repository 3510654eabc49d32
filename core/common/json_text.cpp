#include "core/common/json_text.hpp"

#include <cmath>
#include <optional>
#include <set>
#include <vector>

#include "core/common/error.hpp"
#include "core/common/json_duplicates.hpp"

namespace floorcue {

namespace {

// Line and column (1-based) of byte offset `pos` in `text`.
std::pair<int, int> line_column(std::string_view text, size_t pos) {
  int line = 1;
  int col = 1;
  for (size_t i = 0; i < pos && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return {line, col};
}

// Refuses text nested deeper than kMaxJsonDepth before it is parsed: schema validation and
// the readers walk documents recursively, so a deep one would overflow the stack.
void check_depth(std::string_view text, const std::string& file) {
  int depth = 0;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        const auto [line, col] = line_column(text, i);
        throw Error("JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels",
                    {file, line, col});
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

bool is_scalar(const nlohmann::ordered_json& j) { return !j.is_structured(); }

bool is_flat_array(const nlohmann::ordered_json& j) {
  if (!j.is_array()) return false;
  for (const auto& e : j) {
    if (!is_scalar(e)) return false;
  }
  return true;
}

bool is_array_of_flat_arrays(const nlohmann::ordered_json& j) {
  if (!j.is_array() || j.empty()) return false;
  for (const auto& e : j) {
    if (!is_flat_array(e) || e.empty()) return false;
  }
  return true;
}

std::string inline_array(const nlohmann::ordered_json& j) {
  std::string out = "[";
  for (size_t i = 0; i < j.size(); ++i) {
    if (i > 0) out += ", ";
    out += j[i].dump();
  }
  return out + "]";
}

void dump_value(const nlohmann::ordered_json& j, int indent, std::string& out) {
  const std::string pad(static_cast<size_t>(indent) * 2, ' ');
  const std::string inner(static_cast<size_t>(indent + 1) * 2, ' ');
  if (j.is_object()) {
    if (j.empty()) {
      out += "{}";
      return;
    }
    out += "{\n";
    size_t i = 0;
    for (auto it = j.begin(); it != j.end(); ++it, ++i) {
      out += inner + nlohmann::ordered_json(it.key()).dump() + ": ";
      dump_value(it.value(), indent + 1, out);
      out += (i + 1 < j.size()) ? ",\n" : "\n";
    }
    out += pad + "}";
  } else if (is_flat_array(j)) {
    out += inline_array(j);
  } else if (j.is_array()) {
    out += "[\n";
    const bool rows = is_array_of_flat_arrays(j);
    for (size_t i = 0; i < j.size(); ++i) {
      out += inner;
      if (rows) {
        out += inline_array(j[i]);
      } else {
        dump_value(j[i], indent + 1, out);
      }
      out += (i + 1 < j.size()) ? ",\n" : "\n";
    }
    out += pad + "]";
  } else {
    out += j.dump();
  }
}

// A structural scanner: just enough JSON to know which pointer starts on which line.
class LineScanner {
 public:
  LineScanner(std::string_view text, std::map<std::string, int>& lines) : text_(text), lines_(lines) {}

  void run() {
    skip_ws();
    value("");
  }

 private:
  void skip_ws() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') {
        ++line_;
      } else if (c != ' ' && c != '\t' && c != '\r') {
        break;
      }
      ++pos_;
    }
  }
  bool at_end() const { return pos_ >= text_.size(); }

  // Scans a string starting at '"'; returns its raw (unescaped enough) content.
  std::string string_token() {
    std::string s;
    ++pos_;
    while (!at_end() && text_[pos_] != '"') {
      if (text_[pos_] == '\\' && pos_ + 1 < text_.size()) {
        ++pos_;
        s += text_[pos_] == 'n' ? '\n' : text_[pos_];
      } else {
        if (text_[pos_] == '\n') ++line_;
        s += text_[pos_];
      }
      ++pos_;
    }
    if (!at_end()) ++pos_;
    return s;
  }

  bool value(const std::string& pointer) {
    if (at_end() || ++depth_ > 512) return false;
    lines_.emplace(pointer, line_);
    const char c = text_[pos_];
    bool ok = true;
    if (c == '{') {
      ok = object(pointer);
    } else if (c == '[') {
      ok = array(pointer);
    } else if (c == '"') {
      string_token();
    } else {
      while (!at_end() && std::string_view(",]} \t\r\n").find(text_[pos_]) == std::string_view::npos) {
        ++pos_;
      }
    }
    --depth_;
    return ok;
  }

  bool object(const std::string& pointer) {
    std::set<std::string> keys;
    ++pos_;
    skip_ws();
    if (!at_end() && text_[pos_] == '}') {
      ++pos_;
      return true;
    }
    while (!at_end()) {
      skip_ws();
      if (at_end() || text_[pos_] != '"') return false;
      const int key_line = line_;
      const std::string key = string_token();
      if (!keys.insert(key).second && duplicate_.line == 0) {
        duplicate_ = {json_pointer_append(pointer, key), key_line};
      }
      skip_ws();
      if (at_end() || text_[pos_] != ':') return false;
      ++pos_;
      skip_ws();
      if (!value(json_pointer_append(pointer, key))) return false;
      skip_ws();
      if (at_end()) return false;
      if (text_[pos_] == ',') {
        ++pos_;
        continue;
      }
      if (text_[pos_] == '}') {
        ++pos_;
        return true;
      }
      return false;
    }
    return false;
  }

  bool array(const std::string& pointer) {
    ++pos_;
    skip_ws();
    if (!at_end() && text_[pos_] == ']') {
      ++pos_;
      return true;
    }
    for (size_t index = 0; !at_end(); ++index) {
      skip_ws();
      if (!value(json_pointer_append(pointer, index))) return false;
      skip_ws();
      if (at_end()) return false;
      if (text_[pos_] == ',') {
        ++pos_;
        continue;
      }
      if (text_[pos_] == ']') {
        ++pos_;
        return true;
      }
      return false;
    }
    return false;
  }

  std::string_view text_;
  std::map<std::string, int>& lines_;

 public:
  DuplicateKey duplicate_;  // the first key repeated in its object (line 0 = none)

 private:
  size_t pos_ = 0;
  int line_ = 1;
  int depth_ = 0;
};

}  // namespace

Error json_syntax_error(const nlohmann::json::exception& e, std::string_view text, const std::string& file,
                        int first_line) {
  std::string what = e.what();
  std::optional<size_t> pos;
  if (const auto* syntax = dynamic_cast<const nlohmann::json::parse_error*>(&e)) {
    // "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error ..."
    const auto colon = what.find(": ");
    if (colon != std::string::npos) what = what.substr(colon + 2);
    pos = syntax->byte > 0 ? syntax->byte - 1 : 0;
  } else {
    // "[json.exception.out_of_range.406] number overflow parsing '1e400'"
    const auto bracket = what.find("] ");
    if (bracket != std::string::npos) what = what.substr(bracket + 2);
    const auto open = what.find('\'');
    const auto close = what.rfind('\'');
    if (open != std::string::npos && close > open) {
      const std::string number = what.substr(open + 1, close - open - 1);
      const size_t at = text.find(number);
      if (at != std::string_view::npos) pos = at;
      if (e.id == 406) what = "number " + number + " is out of range (a double holds at most about 1.8e308)";
    }
  }
  SourceLocation where{file, 0, 0, ""};
  if (pos) {
    const auto [line, col] = line_column(text, *pos);
    where.line = line + first_line - 1;
    where.column = col;
  }
  return Error("invalid JSON: " + what, where);
}

nlohmann::ordered_json parse_json(std::string_view text, const std::string& file) {
  check_depth(text, file);
  DuplicateKeyChecker<nlohmann::ordered_json> checker;
  nlohmann::ordered_json doc;
  try {
    doc = nlohmann::ordered_json::parse(
        text.begin(), text.end(),
        [&checker](int depth, nlohmann::ordered_json::parse_event_t event, nlohmann::ordered_json& parsed) {
          return checker(depth, event, parsed);
        });
  } catch (const nlohmann::json::exception& e) {
    throw json_syntax_error(e, text, file);
  }
  if (checker.found()) {
    const DuplicateKey where = find_duplicate_key(text);
    throw Error("duplicate key \"" + checker.key() + "\" (a key may appear only once in an object)",
                {file, where.line, 0, where.pointer});
  }
  return doc;
}

JsonLineIndex::JsonLineIndex(std::string_view text) {
  LineScanner scanner(text, lines_);
  scanner.run();
}

DuplicateKey find_duplicate_key(std::string_view text) {
  std::map<std::string, int> lines;
  LineScanner scanner(text, lines);
  scanner.run();
  return scanner.duplicate_;
}

int JsonLineIndex::line_of(const std::string& pointer) const {
  std::string p = pointer;
  while (true) {
    const auto it = lines_.find(p);
    if (it != lines_.end()) return it->second;
    if (p.empty()) return 0;
    p = p.substr(0, p.rfind('/'));
  }
}

std::string dump_canonical(const nlohmann::ordered_json& doc) {
  std::string out;
  dump_value(doc, 0, out);
  out += "\n";
  return out;
}

double round_to(double value, int decimals) {
  const double scale = std::pow(10.0, decimals);
  const double r = std::round(value * scale) / scale;
  return r == 0.0 ? 0.0 : r;  // no "-0"
}

std::string json_pointer_append(const std::string& pointer, std::string_view token) {
  std::string out = pointer + "/";
  for (const char c : token) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

std::string json_pointer_append(const std::string& pointer, size_t index) {
  return pointer + "/" + std::to_string(index);
}

}  // namespace floorcue
