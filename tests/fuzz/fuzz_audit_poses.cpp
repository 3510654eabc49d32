// Fuzz target: `floorcue audit --poses LOG=EST.tum` (parse_pose_assignments, core/audit/audit_log.hpp).
// The lines before the first empty line are the logs given, the lines after it the --poses values.
#include <algorithm>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "core/audit/audit_log.hpp"
#include "tests/fuzz/support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace floorcue;
  std::istringstream in{std::string(fuzz::as_text(data, size))};
  std::vector<std::string> logs;
  std::vector<std::string> values;
  bool after_blank = false;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() && !after_blank) {
      after_blank = true;
      continue;
    }
    (after_blank ? values : logs).push_back(line);
  }
  fuzz::expect_clean([&] {
    for (const auto& [log, tum] : parse_pose_assignments(values, logs)) {
      // What is parsed names a given log and a trajectory.
      if (tum.empty() || std::find(logs.begin(), logs.end(), log) == logs.end())
        fuzz::property_failed("--poses gave \"" + log + "\" = \"" + tum + "\"");
    }
  });
  return 0;
}
