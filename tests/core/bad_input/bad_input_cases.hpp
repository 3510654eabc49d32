#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace floorcue::test {

// The table of issue 8, "Bad input, told plainly": for every reader of a user's file, the
// malformed inputs tried and the exact message each gives. The test asserts every message and
// docs/bad-input.md is this table printed (bad_input_markdown), so the two cannot drift.

// A reader: what it is called in the table and how a case's input is handed to it.
struct BadInputReader {
  std::string name;         // "native map"
  std::string entry_point;  // "load_semantic_map" (the function the cases call)
  // Reads `path` the way the entry point does; throws floorcue::Error for bad input.
  std::function<void(const std::filesystem::path& path)> read;
  // False when this build lacks the reader (ROS bags); its cases are then skipped, not run.
  std::function<bool()> available = [] { return true; };
};

struct BadInputCase {
  const BadInputReader* reader = nullptr;
  std::string malformation;  // what is wrong with the input, in a few words
  // Writes the input into the empty folder `dir` and returns the path given to the reader.
  std::function<std::filesystem::path(const std::filesystem::path& dir)> make;
  // The message (Error::what()) with `dir` written as <tmp>.
  std::string expected;
};

// Runs one case in a fresh temporary folder: the reader's message with the folder's path
// replaced by <tmp>, "(no error)" when it accepted the input, or "(crash: ...)" for an
// exception that is not a floorcue::Error.
[[nodiscard]] std::string run_bad_input_case(const BadInputCase& c);

[[nodiscard]] const std::vector<BadInputCase>& bad_input_cases();

// docs/bad-input.md: a short introduction and one table per reader.
[[nodiscard]] std::string bad_input_markdown();

// Case lists, one file per family of readers.
void add_map_cases(std::vector<BadInputCase>& out);
void add_maphisto_cases(std::vector<BadInputCase>& out);
void add_log_cases(std::vector<BadInputCase>& out);
void add_config_cases(std::vector<BadInputCase>& out);
void add_binary_cases(std::vector<BadInputCase>& out);

// Helpers for writing inputs.
void write_file(const std::filesystem::path& path, const std::string& bytes);
[[nodiscard]] std::string read_file(const std::filesystem::path& path);
// `text` with the first `from` replaced by `to` (throws std::logic_error when absent, so that
// a case whose base input changed fails loudly).
[[nodiscard]] std::string replace_once(std::string text, const std::string& from, const std::string& to);

// A PNG file whose header claims `width` x `height` grey pixels (IHDR, an empty IDAT, IEND):
// enough for a decoder to read the size, and no pixel data behind it (cases_map.cpp).
[[nodiscard]] std::string png_claiming(uint32_t width, uint32_t height);

}  // namespace floorcue::test
