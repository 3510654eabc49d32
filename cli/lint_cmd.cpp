#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "core/common/error.hpp"
#include "core/lint/lint.hpp"
#include "core/lint/report_format.hpp"

namespace floorcue::cli {

namespace {

struct LintOptions {
  std::vector<std::string> maps;
  std::string format = "text";
  std::string fail_on = "error";
  std::vector<std::string> rules;
  std::string config;
  std::string explain;
  bool list_rules = false;
};

int explain(const std::string& id) {
  const LintRule* rule = find_lint_rule(id);
  if (rule == nullptr) {
    std::cerr << "floorcue lint: error: unknown rule \"" << id
              << "\" (floorcue lint --list-rules shows them)\n";
    return kExitUsage;
  }
  std::cout << explain_rule(*rule);
  return kExitOk;
}

LintConfig make_config(const LintOptions& o) {
  LintConfig config = o.config.empty() ? LintConfig{} : load_lint_config(o.config);
  for (const std::string& r : o.rules) set_rule_level(config, r);
  return config;
}

bool color_output() { return ::isatty(STDOUT_FILENO) != 0 && std::getenv("NO_COLOR") == nullptr; }

int run_lint(const LintOptions& o) {
  if (o.list_rules) {
    std::cout << rules_markdown_table();
    return kExitOk;
  }
  if (!o.explain.empty()) return explain(o.explain);
  if (o.maps.empty()) {
    std::cerr << "floorcue lint: error: name at least one map (or use --explain ID / --list-rules)\n";
    return kExitUsage;
  }
  const LintConfig config = make_config(o);  // an Error here is printed by run_cli (exit 2)
  FormatOptions fo;
  fo.fail_on = o.fail_on == "warning" ? Severity::kWarning
               : o.fail_on == "info"  ? Severity::kInfo
                                      : Severity::kError;
  fo.color = color_output();
  std::vector<LintReport> reports;
  bool io_error = false;
  for (const std::string& m : o.maps) {
    try {
      reports.push_back(lint_path(m, config));
    } catch (const Error& e) {
      std::cerr << "floorcue lint: error: " << e.what() << "\n";
      io_error = true;
    }
  }
  std::cout << format_reports(reports, *lint_format_from_string(o.format), fo);
  if (io_error) return kExitUsage;
  for (const LintReport& r : reports) {
    if (r.fails(fo.fail_on)) return kExitFindings;
  }
  return kExitOk;
}

void register_lint(CLI::App& app, Runner& run) {
  auto o = std::make_shared<LintOptions>();
  CLI::App* sub = app.add_subcommand(
      "lint",
      "Check maps for defects that hurt localization (docs/lint-rules.md). Exit 0 when no finding\n"
      "reaches --fail-on, 1 when one does, 2 for usage or I/O errors");
  sub->add_option("maps", o->maps,
                  "Maps: NAME.floorcue.json files or MAPhisto folders (or their floor.config)");
  sub->add_option("--format", o->format,
                  "Output: text (grouped by file), json (schemas/lint-report.schema.json), "
                  "github (Actions annotations), junit (XML)")
      ->check(CLI::IsMember({"text", "json", "github", "junit"}))
      ->capture_default_str();
  sub->add_option("--fail-on", o->fail_on, "Lowest severity that makes the exit code 1")
      ->check(CLI::IsMember({"error", "warning", "info"}))
      ->capture_default_str();
  // One value per --rule, so that `--rule FC302=off MAP` leaves MAP to the positional list.
  sub->add_option("--rule", o->rules,
                  "Set a rule's level: ID=off|info|warning|error (ID or name; repeatable)")
      ->allow_extra_args(false);
  sub->add_option("--config", o->config,
                  "lint.json with rule levels and parameters "
                  "(schemas/lint-config.schema.json); --rule wins over it")
      ->check(CLI::ExistingFile);
  sub->add_option("--explain", o->explain, "Print what rule ID checks, why, and how to fix it");
  sub->add_flag("--list-rules", o->list_rules, "Print the table of rules");
  sub->callback([o, &run] { run = [o] { return run_lint(*o); }; });
}

}  // namespace

FLOORCUE_COMMAND(20, register_lint);

}  // namespace floorcue::cli
