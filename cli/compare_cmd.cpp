// floorcue compare: does an edited map localize better? The same logs and seeds with both
// maps, the change in success rate, ATE and convergence time (docs/evaluation.md).

#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/evaluate_cmd.hpp"
#include "cli/map_input.hpp"
#include "core/common/error.hpp"
#include "core/eval/compare.hpp"
#include "core/eval/report.hpp"

namespace floorcue::cli {

namespace {

struct CompareCmdOptions {
  std::string map_a;
  std::string map_b;
  std::vector<std::string> logs;
  std::string output;
  EvaluationFlags flags;
  // --simulate N --seed K: reserved for the simulator (core/sim), see run_compare. The
  // localizer's seeds come from --config (default 1) and are the same for both maps.
};

std::string signed_text(double v, int decimals, const char* unit) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%+.*f%s", decimals, v, unit);
  return buf;
}

void print_rows(const Comparison& c) {
  std::printf("%-24s %-13s %-13s %-20s %s\n", "runs", "success A->B", "change", "ATE change",
              "convergence change");
  std::vector<ComparisonRow> rows{c.overall};
  rows.insert(rows.end(), c.methods.begin(), c.methods.end());
  rows.insert(rows.end(), c.rooms.begin(), c.rooms.end());
  for (const ComparisonRow& r : rows) {
    char success[32];
    std::snprintf(success, sizeof success, "%.0f%%->%.0f%%", 100 * r.a.success_rate(),
                  100 * r.b.success_rate());
    const auto ate = r.ate_change_m();
    const auto conv = r.convergence_change_s();
    std::printf("%-24s %-13s %+5.0f pp      %-20s %s\n", r.label.c_str(), success, r.success_change_pp(),
                ate ? signed_text(*ate, 3, " m").c_str() : "-",
                conv ? signed_text(*conv, 1, " s").c_str() : "-");
  }
}

int run_compare(const CompareCmdOptions& o) {
  if (o.output.empty()) throw Error("compare needs -o REPORT_DIR");
  std::vector<std::filesystem::path> logs(o.logs.begin(), o.logs.end());
  // ---- --simulate N --seed K goes here (core/sim, the lead's): simulate N logs on MAP_B into
  // REPORT_DIR/simulated/ and append their paths to `logs`; compare_maps takes any log list.
  if (logs.empty()) throw Error("compare needs --logs LOG...");
  const SemanticMap a = load_localization_map(o.map_a);
  const SemanticMap b = load_localization_map(o.map_b);
  CompareOptions options;
  options.output_dir = o.output;
  options.evaluation = evaluation_options(o.flags, b, {});
  const Comparison c = compare_maps({&a, o.map_a}, {&b, o.map_b}, logs, options);
  write_comparison_report(c, options);
  print_rows(c);
  std::printf("%s\n", c.verdict.c_str());
  std::printf("report: %s\n", (std::filesystem::path(o.output) / "compare.md").string().c_str());
  return kExitOk;
}

void register_compare(CLI::App& app, Runner& run) {
  auto o = std::make_shared<CompareCmdOptions>();
  CLI::App* sub = app.add_subcommand("compare",
                                     "Localize the same logs with two maps and the same seeds, and report "
                                     "the change in success rate, ATE and "
                                     "convergence time, overall and per room (docs/evaluation.md)");
  sub->add_option("map_a", o->map_a, "The reference map (e.g. before an edit)")->required();
  sub->add_option("map_b", o->map_b,
                  "The map to judge (e.g. after an edit); its rooms group the per-room rows")
      ->required();
  sub->add_option("--logs", o->logs, "Logs with ground truth, recorded on both maps' level");
  sub->add_option("-o,--output", o->output, "Report folder: compare.json, compare.md, a/ and b/ reports")
      ->required();
  add_evaluation_flags(*sub, o->flags, /*with_seed=*/false);  // --seed is the simulator's
  sub->callback([o, &run] { run = [o] { return run_compare(*o); }; });
}

}  // namespace

FLOORCUE_COMMAND(85, register_compare);

}  // namespace floorcue::cli
