// floorcue evaluate: the success rate and ATE of the paper's Sec. IV-B, for one estimated
// trajectory (--estimate) or for the localizer run over logs (docs/evaluation.md).

#include "cli/evaluate_cmd.hpp"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <memory>

#include "cli/commands.hpp"
#include "cli/map_input.hpp"
#include "cli/triple.hpp"
#include "core/common/error.hpp"
#include "core/eval/log_truth.hpp"
#include "core/eval/partial.hpp"
#include "core/eval/report.hpp"
#include "core/eval/shard.hpp"
#include "core/eval/summary.hpp"
#include "core/localization/localization_map.hpp"
#include "core/log/tum_trajectory.hpp"

namespace floorcue::cli {

namespace {

struct EvaluateOptions {
  std::vector<std::string> inputs;  // LOG with --estimate, else MAP LOG...
  std::string estimate;
  bool json = false;
  std::string output;
  std::string shard;  // "K/N": run only that slice of the runs, write a partial result
  EvaluationFlags flags;
};

struct MergeOptions {
  std::vector<std::string> partials;
  std::string output;
};

void print_metrics(const RunMetrics& m, const std::string& estimate, const std::string& log) {
  std::printf("estimate:        %s (%zu poses within the ground truth's time span)\n", estimate.c_str(),
              m.estimates);
  std::printf("log:             %s\n", log.c_str());
  std::printf("success:         %s\n", m.success ? "yes" : "no");
  std::printf("convergence:     %s\n", m.convergence_s ? (format_number(m.convergence_s, 3) + " s").c_str()
                                                       : "never (no estimate within the radius)");
  if (m.ate_m) {
    std::printf("ATE:             %.4f m, %.4f rad (after convergence)\n", *m.ate_m, *m.ate_rad);
    std::printf("diverged:        %.2f%% of the time after convergence\n", 100.0 * m.diverged_fraction);
  }
}

int run_score_estimate(const EvaluateOptions& o) {
  if (o.inputs.size() != 1) {
    throw Error("--estimate scores one trajectory against one LOG: give exactly one log");
  }
  const LogTruth truth = read_log_truth(o.inputs[0]);
  const std::vector<StampedPose> est = read_tum(o.estimate);
  const RunMetrics m = evaluate_trajectory(est, truth.ground_truth, truth.span);
  if (o.json) {
    nlohmann::ordered_json j;
    j["success"] = m.success;
    j["convergence_s"] = optional_number(m.convergence_s);
    j["ate_m"] = optional_number(m.ate_m);
    j["ate_rad"] = optional_number(m.ate_rad);
    j["diverged_fraction"] = m.diverged_fraction;
    j["estimates"] = m.estimates;
    std::printf("%s\n", j.dump().c_str());
  } else {
    print_metrics(m, o.estimate, o.inputs[0]);
  }
  return kExitOk;
}

void print_method_summary(const EvaluationResult& r) {
  std::printf("%-7s %-9s %-12s %-28s %s\n", "method", "runs", "success", "ATE (successful runs)",
              "convergence");
  for (const Method m : r.methods) {
    const RunSummary s = summarize(select_runs(r, m));
    const std::string ate =
        s.mean_ate_m ? format_number(s.mean_ate_m, 3) + " m / " + format_number(s.mean_ate_rad, 3) + " rad"
                     : "-";
    std::printf("%-7s %-9zu %3.0f%% (%zu)   %-28s %s\n", to_string(m), s.runs, 100.0 * s.success_rate(),
                s.successes, ate.c_str(),
                s.mean_convergence_s ? (format_number(s.mean_convergence_s, 1) + " s").c_str() : "-");
  }
}

// --shard K/N: the runs of one slice, DIR/part-K-of-N.json for `evaluate merge`.
int run_evaluate_shard(const EvaluateOptions& o, const SemanticMap& map, const EvaluationOptions& options,
                       const std::vector<std::filesystem::path>& logs) {
  const Shard shard = parse_shard(o.shard);
  const ShardRun s = run_evaluation_shard(map, o.inputs[0], logs, options, shard, o.output);
  const std::vector<EvaluatedRun>& runs = s.result.results;
  if (runs.empty()) {
    std::printf("shard %s: none of the %zu runs (more shards than runs)\n", shard.to_string().c_str(),
                s.result.planned_runs);
  } else {
    std::printf("shard %s: %zu of %zu runs (%zu..%zu)\n", shard.to_string().c_str(), runs.size(),
                s.result.planned_runs, runs.front().job + 1, runs.back().job + 1);
  }
  std::printf("partial result: %s\n", s.partial.string().c_str());
  return kExitOk;
}

int run_evaluate(const EvaluateOptions& o) {
  if (!o.estimate.empty()) {
    if (!o.shard.empty())
      throw Error("--shard splits the runs of MAP LOG...; it does not go with --estimate");
    return run_score_estimate(o);
  }
  if (o.inputs.size() < 2) throw Error("evaluate needs MAP LOG... (or --estimate EST.tum LOG)");
  if (o.output.empty()) throw Error("evaluate MAP LOG... needs -o REPORT_DIR");
  const std::filesystem::path dir(o.output);
  if (!o.shard.empty()) (void)parse_shard(o.shard);  // a bad K/N before any work
  const SemanticMap map = load_localization_map(o.inputs[0]);
  const EvaluationOptions options = evaluation_options(o.flags, map, dir / "runs");
  const std::vector<std::filesystem::path> logs(o.inputs.begin() + 1, o.inputs.end());
  if (!o.shard.empty()) return run_evaluate_shard(o, map, options, logs);
  const EvaluationResult result = run_evaluation(map, o.inputs[0], logs, options);
  write_evaluation_report(result, map, dir);
  print_method_summary(result);
  std::printf("report:  %s\n", (dir / "report.md").string().c_str());
  return kExitOk;
}

// `evaluate merge PART... -o DIR`: the report of the whole evaluation from its shards.
int run_evaluate_merge(const MergeOptions& o) {
  const std::filesystem::path dir(o.output);
  const std::vector<std::filesystem::path> parts(o.partials.begin(), o.partials.end());
  SemanticMap map;
  const EvaluationResult result = merge_evaluation_partials(parts, load_localization_map, dir, map);
  write_evaluation_report(result, map, dir);
  print_method_summary(result);
  std::printf("merged %zu partial results: %zu runs\n", parts.size(), result.results.size());
  std::printf("report:  %s\n", (dir / "report.md").string().c_str());
  return kExitOk;
}

void register_evaluate(CLI::App& app, Runner& run) {
  auto o = std::make_shared<EvaluateOptions>();
  auto m = std::make_shared<MergeOptions>();
  CLI::App* sub =
      app.add_subcommand("evaluate",
                         "Success rate, convergence time and ATE (paper Sec. IV-B): of one TUM trajectory "
                         "(--estimate EST LOG), or "
                         "of the localizer run over logs (MAP LOG... -o DIR; docs/evaluation.md)");
  sub->add_option("inputs", o->inputs, "MAP LOG... (or, with --estimate, one LOG with ground truth)");
  sub->add_option("--estimate", o->estimate, "A TUM trajectory to score against the LOG's ground truth");
  sub->add_flag("--json", o->json, "With --estimate: one JSON object on stdout");
  sub->add_option("-o,--output", o->output, "Report folder (report.json, report.md, plots, runs/)");
  sub->add_option("--shard", o->shard,
                  "K/N: run only the K-th of N slices of the (log, method, run) runs and write "
                  "DIR/part-K-of-N.json; `evaluate merge` makes the report (docs/evaluation.md)");
  add_evaluation_flags(*sub, o->flags);
  CLI::App* merge = sub->add_subcommand(
      "merge",
      "The report of a sharded evaluation from its partial results (all N of them), the same as one "
      "unsharded run would write");
  merge->add_option("partials", m->partials, "part-K-of-N.json files of evaluate --shard")->required();
  merge
      ->add_option("-o,--output", m->output,
                   "Report folder (report.json, report.md, timings.json, plots, runs/)")
      ->required();
  sub->callback([o, m, merge, &run] {
    if (merge->parsed()) {
      run = [m] { return run_evaluate_merge(*m); };
    } else {
      run = [o] { return run_evaluate(*o); };
    }
  });
}

// "\rruns: 3/40" on a terminal.
class ProgressCounter {
 public:
  explicit ProgressCounter(bool enabled) : enabled_(enabled) {}
  void show(size_t done, size_t total) const {
    if (!enabled_) return;
    std::fprintf(stderr, "\rruns: %zu/%zu", done, total);
    if (done == total) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  bool enabled_;
};

}  // namespace

void add_evaluation_flags(CLI::App& sub, EvaluationFlags& f, bool with_seed) {
  sub.add_option("--methods", f.methods,
                 "Comma-separated: mcl, hmcl, smcl, hsmcl, tmcl, amcl (default: mcl, hmcl, smcl, hsmcl)");
  sub.add_option("--runs", f.runs, "Runs per log and method, run r with seed S + r (default 5)");
  f.particles_opt = sub.add_option("--particles", f.particles, "Particles (default: the config's, 10000)");
  if (with_seed) {
    f.seed_opt = sub.add_option("--seed", f.seed, "Seed S of the first run (default: the config's, 1)");
  }
  sub.add_option("--threads", f.threads,
                 "Runs in parallel (default: all cores); results do not depend on it");
  sub.add_option("--config", f.config, "localizer.json (schemas/localizer-config.schema.json)");
  sub.add_option("--rooms", f.rooms,
                 "Room classifier for hmcl, hsmcl (default: trained on the other logs, leave-one-log-out)");
  sub.add_option("--level", f.level, "Level id the logs were recorded on (default: the first)");
  f.track_opt = sub.add_option("--track", f.track,
                               "Track instead of localizing globally: start every run around its log's first "
                               "ground-truth pose, with this SX,SY,SYAW std (e.g. 0.2,0.2,0.1)")
                    ->expected(0, 1)
                    ->default_str("0.2,0.2,0.1");
  sub.add_flag("-q,--quiet", f.quiet, "No progress or notes on stderr");
}

EvaluationOptions evaluation_options(const EvaluationFlags& f, const SemanticMap& map,
                                     const std::filesystem::path& runs_dir) {
  EvaluationOptions o;
  o.methods = methods_from_list(f.methods);
  if (f.runs < 1) throw Error("--runs must be at least 1");
  o.runs = f.runs;
  o.localizer = f.config.empty() ? LocalizerConfig{} : load_localizer_config(f.config);
  if (f.particles_opt != nullptr && f.particles_opt->count() > 0) o.localizer.particles = f.particles;
  if (f.seed_opt != nullptr && f.seed_opt->count() > 0) o.localizer.seed = f.seed;
  if (f.threads < 0) throw Error("--threads must not be negative");
  o.threads = f.threads;
  if (!f.rooms.empty()) o.rooms = f.rooms;
  o.level = level_index(map, f.level);
  if (f.track_opt != nullptr && f.track_opt->count() > 0) {
    o.track_std = parse_triple(f.track.empty() ? "0.2,0.2,0.1" : f.track, "--track");
  }
  o.runs_dir = runs_dir;
  if (!f.quiet) {
    auto counter = std::make_shared<ProgressCounter>(::isatty(STDERR_FILENO) != 0);
    o.on_progress = [counter](size_t done, size_t total) { counter->show(done, total); };
    o.on_note = [](const std::string& note) { std::cerr << note << "\n"; };
  }
  return o;
}

FLOORCUE_COMMAND(80, register_evaluate);

}  // namespace floorcue::cli
