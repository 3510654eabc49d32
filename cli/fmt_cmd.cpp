#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "core/common/atomic_write.hpp"
#include "core/common/error.hpp"
#include "core/map/native_format.hpp"

namespace floorcue::cli {

namespace {

struct FmtOptions {
  std::vector<std::string> maps;
  bool check = false;
};

int run_fmt(const FmtOptions& o) {
  int status = kExitOk;
  for (const std::string& file : o.maps) {
    try {
      const std::string text = read_file(file);
      SemanticMap map = parse_semantic_map(text, file, {.load_images = false});
      const std::string canonical = to_canonical_text(map);
      if (canonical == text) continue;
      if (o.check) {
        std::cout << file << ": not in canonical form (run: floorcue fmt " << file << ")\n";
        status = std::max(status, kExitFindings);
      } else {
        write_file_atomic(file, canonical);
        std::cout << file << ": rewritten\n";
      }
    } catch (const Error& e) {
      std::cerr << "floorcue fmt: error: " << e.what() << "\n";
      status = kExitUsage;
    }
  }
  return status;
}

}  // namespace

namespace {
void register_fmt(CLI::App& app, Runner& run) {
  auto o = std::make_shared<FmtOptions>();
  CLI::App* sub = app.add_subcommand(
      "fmt", "Rewrite maps in canonical form (stable key order, sorted ids, fixed precision)");
  sub->add_option("maps", o->maps, "Map files (NAME.floorcue.json)")->required()->check(CLI::ExistingFile);
  sub->add_flag("--check", o->check, "Change nothing; exit 1 if a file is not canonical (for CI)");
  sub->callback([o, &run] { run = [o] { return run_fmt(*o); }; });
}

}  // namespace

FLOORCUE_COMMAND(40, register_fmt);

}  // namespace floorcue::cli
