// floorcue compare: does an edited map localize better? The same logs and seeds with both
// maps, the change in success rate, ATE and convergence time (docs/evaluation.md).

#include <cstdio>
#include <memory>
#include <optional>

#include "cli/commands.hpp"
#include "cli/evaluate_cmd.hpp"
#include "cli/map_input.hpp"
#include "core/common/error.hpp"
#include "core/eval/compare.hpp"
#include "core/eval/compare_shard.hpp"
#include "core/eval/report.hpp"
#include "core/sim/simulator.hpp"

namespace floorcue::cli {

namespace {

struct CompareCmdOptions {
  std::string map_a;
  std::string map_b;
  std::vector<std::string> logs;
  std::string output;
  EvaluationFlags flags;
  // Without logs: --simulate N logs of --duration S in the world --world (default MAP_B),
  // seeds K, K+1, ... The localizer's seeds come from --config (default 1), the same for both maps.
  int simulate = 0;
  uint64_t sim_seed = 1;
  double duration_s = 120.0;
  std::string world;
  std::string shard;  // "K/N": one slice of both maps' runs, a partial result for `compare merge`
};

struct CompareMergeOptions {
  std::vector<std::string> partials;
  std::string output;
};

// N logs of the robot driving through one world (a map standing for the true building, its
// objects as mapped), so that both maps are judged against the same reality.
std::vector<std::filesystem::path> simulate_logs(const CompareCmdOptions& o) {
  const std::string world_path = o.world.empty() ? o.map_b : o.world;
  const SemanticMap world = load_localization_map(world_path);
  const std::filesystem::path dir = std::filesystem::path(o.output) / "simulated";
  std::filesystem::create_directories(dir);
  std::vector<std::filesystem::path> logs;
  for (int i = 0; i < o.simulate; ++i) {
    sim::SimulationConfig c;
    c.world = sim::WorldConfig::for_true_map();
    c.seed = o.sim_seed + static_cast<uint64_t>(i);
    c.duration_s = o.duration_s;
    c.level = level_index(world, o.flags.level);
    const std::filesystem::path log = dir / ("sim-" + std::to_string(c.seed) + ".jsonl.gz");
    const sim::SimulationSummary s = sim::simulate_to_file(world, c, log);
    if (!o.flags.quiet) {
      std::fprintf(stderr, "simulated %s: %.0f s, %.1f m in the world of %s\n", log.string().c_str(),
                   s.duration_s, s.distance_m, world_path.c_str());
    }
    logs.push_back(log);
  }
  return logs;
}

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

void print_comparison(const Comparison& c, const CompareOptions& options) {
  write_comparison_report(c, options);
  print_rows(c);
  std::printf("%s\n", c.verdict.c_str());
  std::printf("report: %s\n", (options.output_dir / "compare.md").string().c_str());
}

int run_compare(const CompareCmdOptions& o) {
  if (o.map_a.empty() || o.map_b.empty())
    throw Error("compare needs MAP_A MAP_B (or: compare merge PART... -o DIR)");
  if (o.output.empty()) throw Error("compare needs -o REPORT_DIR");
  std::vector<std::filesystem::path> logs(o.logs.begin(), o.logs.end());
  if (logs.empty() && o.simulate <= 0) throw Error("compare needs --logs LOG... or --simulate N");
  if (!logs.empty() && o.simulate > 0) throw Error("give either --logs or --simulate, not both");
  if (!o.shard.empty() && o.simulate > 0) {
    throw Error(
        "--shard needs --logs: simulate the logs first (floorcue simulate), so that every shard reads the "
        "same files");
  }
  const std::optional<Shard> shard = o.shard.empty() ? std::nullopt : std::optional(parse_shard(o.shard));
  if (logs.empty()) logs = simulate_logs(o);
  const SemanticMap a = load_localization_map(o.map_a);
  const SemanticMap b = load_localization_map(o.map_b);
  CompareOptions options;
  options.output_dir = o.output;
  options.evaluation = evaluation_options(o.flags, b, {});
  if (shard) {
    const std::filesystem::path part = run_compare_shard({&a, o.map_a}, {&b, o.map_b}, logs, options, *shard);
    std::printf("shard %s of the comparison\npartial result: %s\n", shard->to_string().c_str(),
                part.string().c_str());
    return kExitOk;
  }
  print_comparison(compare_maps({&a, o.map_a}, {&b, o.map_b}, logs, options), options);
  return kExitOk;
}

// `compare merge PART... -o DIR`: the comparison from its shards' partial results.
int run_compare_merge(const CompareMergeOptions& o) {
  CompareOptions options;
  options.output_dir = o.output;
  const std::vector<std::filesystem::path> parts(o.partials.begin(), o.partials.end());
  const Comparison c = merge_compare_partials(parts, load_localization_map, options);
  print_comparison(c, options);
  return kExitOk;
}

void register_compare(CLI::App& app, Runner& run) {
  auto o = std::make_shared<CompareCmdOptions>();
  auto m = std::make_shared<CompareMergeOptions>();
  CLI::App* sub = app.add_subcommand("compare",
                                     "Localize the same logs with two maps and the same seeds, and report "
                                     "the change in success rate, ATE and "
                                     "convergence time, overall and per room (docs/evaluation.md)");
  sub->add_option("map_a", o->map_a, "The reference map (e.g. before an edit)");
  sub->add_option("map_b", o->map_b,
                  "The map to judge (e.g. after an edit); its rooms group the per-room rows");
  sub->add_option("--logs", o->logs, "Logs with ground truth, recorded on both maps' level");
  sub->add_option(
         "--simulate", o->simulate,
         "Without --logs: simulate N logs in one world (see --world) and localize those (docs/simulation.md)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--seed", o->sim_seed, "With --simulate: seed of the first simulated log (default 1)");
  sub->add_option("--duration", o->duration_s, "With --simulate: seconds per log (default 120)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--world", o->world,
                  "With --simulate: the map that stands for the true building (default MAP_B)");
  sub->add_option("-o,--output", o->output, "Report folder: compare.json, compare.md, a/ and b/ reports");
  sub->add_option("--shard", o->shard,
                  "K/N, with --logs: run only the K-th of N slices of both maps' runs and write "
                  "DIR/part-K-of-N.json; `compare merge` makes the report (docs/evaluation.md)");
  add_evaluation_flags(*sub, o->flags, /*with_seed=*/false);  // --seed is the simulator's
  CLI::App* merge = sub->add_subcommand(
      "merge",
      "The report of a sharded comparison from its partial results (all N of them), the same as one "
      "unsharded run would write");
  merge->add_option("partials", m->partials, "part-K-of-N.json files of compare --shard")->required();
  merge->add_option("-o,--output", m->output, "Report folder: compare.json, compare.md, a/ and b/ reports")
      ->required();
  sub->callback([o, m, merge, &run] {
    if (merge->parsed()) {
      run = [m] { return run_compare_merge(*m); };
    } else {
      run = [o] { return run_compare(*o); };
    }
  });
}

}  // namespace

FLOORCUE_COMMAND(85, register_compare);

}  // namespace floorcue::cli
