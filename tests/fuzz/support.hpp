#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/error.hpp"

// What every libFuzzer target here shares (docs/fuzzing.md).
//
// The contract a target checks: a reader given any bytes either returns or throws
// floorcue::Error. Any other exception escapes the target and libFuzzer reports it as a crash,
// as it does for sanitizer reports, timeouts and memory blow-ups: each is a bug to fix.
namespace floorcue::fuzz {

// A folder of this process's own for files a reader must find on disk (under $TMPDIR or /tmp;
// removed at exit).
[[nodiscard]] const std::filesystem::path& work_dir();

// Writes `bytes` to work_dir()/name (plain write: the fuzzer is the only reader) and returns
// the path.
std::filesystem::path write_file(const std::string& name, std::string_view bytes);

[[nodiscard]] inline std::string_view as_text(const uint8_t* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// Runs `read`; a floorcue::Error is the expected answer to bad input and is swallowed.
template <class Read>
void expect_clean(Read&& read) {
  try {
    read();
  } catch (const floorcue::Error&) {
  }
}

// Aborts with `what` on stderr: a property the target checks does not hold.
[[noreturn]] void property_failed(const std::string& what);

// The project's source folder (for seeds and fixtures built at start-up).
[[nodiscard]] std::filesystem::path source_dir();

// Seeds a target makes itself (inputs that are easier to generate than to keep, e.g. a small
// visibility cache). When FLOORCUE_FUZZ_WRITE_SEEDS names a folder, LLVMFuzzerInitialize writes
// them there and exits; tests/fuzz/run adds them to the corpus.
void write_seeds_if_asked(const std::vector<std::string>& seeds);

}  // namespace floorcue::fuzz
