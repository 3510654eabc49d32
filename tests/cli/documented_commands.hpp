#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace floorcue::test {

// A command line the documentation shows: a line of a ```sh (or unlabelled) code block, with
// its backslash or indented continuations, or an inline `code span`, in README.md or
// docs/*.md. Comments (` # ...`) are dropped and white space is folded.
struct DocumentedCommand {
  std::string file;  // relative to the source tree, e.g. "docs/cad-import.md"
  int line = 0;
  std::string text;
};

// What counts as a command: `floorcue ...` and `floorcue-editor ...` (inline spans only with
// an argument: `floorcue lint` names a command, `floorcue lint MAP...` shows how to run it),
// programs under build*/ (tests, cli, editor), bash / ctest / cmake, and executable files of the
// source tree (docs/cad-example/run.sh, tests/fuzz/run); leading VAR=value settings are kept.
[[nodiscard]] std::vector<DocumentedCommand> documented_commands(const std::filesystem::path& source_dir,
                                                                 const std::filesystem::path& markdown);

// README.md and docs/*.md, in that order.
[[nodiscard]] std::vector<std::filesystem::path> documentation_files(const std::filesystem::path& source_dir);

}  // namespace floorcue::test
