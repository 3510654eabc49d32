// Fuzz target: the sensor-log v1 reader (core/log/log_reader.hpp, spec/log-format-v1.md):
// the bytes are a log file (plain, or gzip when they start like one); every record is read.
#include <cstdint>

#include "core/log/log_reader.hpp"
#include "tests/fuzz/support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace floorcue;
  const std::filesystem::path path = fuzz::write_file("log.jsonl", fuzz::as_text(data, size));
  fuzz::expect_clean([&] {
    LogReader reader(path);
    while (reader.next()) {
    }
  });
  return 0;
}
