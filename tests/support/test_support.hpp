#pragma once

#include <filesystem>
#include <numbers>
#include <string>

namespace floorcue::test {

// One pi for every test file (a unity batch holds several of them: docs/build-times.md).
inline constexpr double kPi = std::numbers::pi;

// Paths set at build time (STYLE.md rule 11), never the working directory.
[[nodiscard]] std::filesystem::path source_dir();
[[nodiscard]] std::filesystem::path test_data_dir();  // tests/data
// ../shared/data beside the checkout; may be absent (a user's fresh clone).
[[nodiscard]] std::filesystem::path shared_data_dir();
[[nodiscard]] bool has_shared_data(const std::string& sub);
[[nodiscard]] std::filesystem::path cli_binary();

// A fresh empty folder under the system temp dir, removed when the object dies.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }
  [[nodiscard]] std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};
// `p` as one word for the shell: in single quotes, a ' inside written as '\''.
[[nodiscard]] std::string shell_quote(const std::filesystem::path& p);
// Runs the floorcue binary with `args` (a shell-quoted string, see shell_quote).
[[nodiscard]] CommandResult run_floorcue(const std::string& args);

// A Python 3 that can `import module` (FLOORCUE_PYTHON, /usr/bin/python3, python3 on PATH: the
// PATH python may be one without Debian's python3-* modules), or "" when none can.
[[nodiscard]] const std::string& python_with_module(const std::string& module);

void write_text(const std::filesystem::path& path, const std::string& text);
[[nodiscard]] std::string read_text(const std::filesystem::path& path);

}  // namespace floorcue::test

// Skips the current test when ../shared/data/<sub> is absent.
#define FLOORCUE_REQUIRE_SHARED_DATA(sub)                                   \
  do {                                                                      \
    if (!::floorcue::test::has_shared_data(sub))                            \
      GTEST_SKIP() << "../shared/data/" << sub << " not present; skipping"; \
  } while (0)
