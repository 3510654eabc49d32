#include "tests/core/bad_input/bad_input_cases.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "core/common/error.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue::test {

namespace fs = std::filesystem;

void write_file(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("base input has no \"" + from + "\"");
  return text.replace(at, from.size(), to);
}

namespace {

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  if (from.empty()) return text;
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

// A message as one markdown table cell: a code span, '|' escaped, bytes that are not
// printable ASCII written as \xNN so the document stays valid UTF-8.
std::string cell_code(const std::string& text) {
  std::string out = "`";
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '|') {
      out += "\\|";
    } else if (c == '`') {
      out += "'";
    } else if (c < 0x20 || c >= 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof(hex), "\\x%02X", c);
      out += hex;
    } else {
      out += ch;
    }
  }
  return out + "`";
}

std::string cell_text(const std::string& text) { return replace_all(text, "|", "\\|"); }

constexpr const char* kIntro = R"(# Bad input, told plainly

Every reader of a file a user hands to floorcue answers bad input with one error line that names
the file, the place (line, JSON pointer or byte offset) and what was expected; never a crash, a
hang or a huge allocation, and never a silent guess. This page lists, for each reader, the
malformed inputs that are tried and the exact message each gives. `<tmp>` stands for the
temporary folder the input was written to.

The table is generated: `tests/core/bad_input/` holds the cases, `test_core_bad_input` asserts
every message and that this file is what the table prints. After changing a case or a message:

```sh
build/tests/test_core_bad_input --markdown > docs/bad-input.md
```

Limits: a sensor log line longer than 64 MiB is refused (the spec's lines are a few kB; the
reader stops reading at the limit instead of buffering the line).
)";

}  // namespace

std::string run_bad_input_case(const BadInputCase& c) {
  const TempDir tmp;
  std::string message;
  try {
    const fs::path input = c.make(tmp.path());
    c.reader->read(input);
    message = "(no error)";
  } catch (const Error& e) {
    message = e.what();
  } catch (const std::exception& e) {
    message = std::string("(crash: ") + e.what() + ")";
  }
  return replace_all(message, tmp.path().string(), "<tmp>");
}

const std::vector<BadInputCase>& bad_input_cases() {
  static const std::vector<BadInputCase> cases = [] {
    std::vector<BadInputCase> out;
    add_map_cases(out);
    add_maphisto_cases(out);
    add_log_cases(out);
    add_config_cases(out);
    add_binary_cases(out);
    return out;
  }();
  return cases;
}

std::string bad_input_markdown() {
  std::string out = kIntro;
  const BadInputReader* current = nullptr;
  for (const BadInputCase& c : bad_input_cases()) {
    if (c.reader != current) {
      current = c.reader;
      out += "\n## " + current->name + "\n\n`" + current->entry_point + "`\n\n";
      out += "| input | message |\n| --- | --- |\n";
    }
    out += "| " + cell_text(c.malformation) + " | " + cell_code(c.expected) + " |\n";
  }
  return out;
}

}  // namespace floorcue::test
