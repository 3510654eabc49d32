#include <algorithm>
#include <functional>
#include <iostream>
#include <utility>
#include <vector>

#include "cli/commands.hpp"
#include "core/common/build_info.hpp"
#include "core/common/error.hpp"

namespace floorcue::cli {

namespace {
std::vector<std::pair<int, Register>>& registry() {
  static std::vector<std::pair<int, Register>> commands;
  return commands;
}
}  // namespace

CommandRegistration::CommandRegistration(int order, Register add) { registry().emplace_back(order, add); }

int run_cli(int argc, const char* const* argv) {
  CLI::App app{
      "floorcue: abstract semantic maps over floor plans, for robots that localize with LiDAR\n"
      "and object detections (Zimmerman et al., \"Long-Term Localization using Semantic Cues\n"
      "in Floor Plan Maps\").\n\nExit codes: 0 success, 1 findings or failed checks, 2 usage or I/O errors.",
      "floorcue"};
  app.require_subcommand(1);
  // Computed only when asked for: the CAD line loads the formats plugin.
  app.set_version_flag("--version", std::function<std::string()>([] { return version_text(); }),
                       "The version, the git commit and the optional parts built in");
  Runner run;
  auto commands = registry();
  std::stable_sort(commands.begin(), commands.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [order, add] : commands) add(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }
  if (!run) return kExitUsage;
  try {
    return run();
  } catch (const Error& e) {
    std::cerr << "floorcue: error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "floorcue: internal error: " << e.what() << "\n";
    return kExitUsage;
  }
}

}  // namespace floorcue::cli
