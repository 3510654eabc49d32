#include "core/eval/report.hpp"

#include <cstdio>
#include <sstream>

#include "core/common/atomic_write.hpp"
#include "core/common/json_text.hpp"
#include "core/common/schema.hpp"
#include "core/eval/plots.hpp"
#include "core/eval/summary.hpp"
#include "core/render/png.hpp"

namespace floorcue {

namespace {

using Json = nlohmann::ordered_json;

}  // namespace

Json run_summary_json(const RunSummary& s) {
  Json j;
  j["runs"] = s.runs;
  j["successes"] = s.successes;
  j["success_rate"] = round_to(s.success_rate(), 6);
  j["mean_ate_m"] = optional_number(s.mean_ate_m);
  j["mean_ate_rad"] = optional_number(s.mean_ate_rad);
  j["mean_convergence_s"] = optional_number(s.mean_convergence_s);
  return j;
}

Json parameters_json(const EvaluationResult& r) {
  Json p;
  p["methods"] = Json::array();
  for (const Method m : r.methods) p["methods"].push_back(to_string(m));
  p["runs"] = r.runs;
  p["particles"] = r.localizer.particles;
  p["seed"] = r.localizer.seed;
  p["metrics"] = {{"max_translation_error_m", r.metrics.max_translation_error_m},
                  {"max_yaw_error_rad", r.metrics.max_yaw_error_rad},
                  {"convergence_deadline_fraction", r.metrics.convergence_deadline_fraction},
                  {"max_diverged_fraction", r.metrics.max_diverged_fraction}};
  p["localizer"] = to_json(r.localizer);
  if (r.track_std) p["track_std"] = Json::array({r.track_std->x_m, r.track_std->y_m, r.track_std->yaw_rad});
  return p;
}

namespace {

Json run_json(const EvaluationResult& result, const EvaluatedRun& r, const std::filesystem::path& dir) {
  Json j;
  j["log"] = result.logs[r.log].name;
  j["method"] = to_string(r.method);
  j["run"] = r.run;
  j["seed"] = r.seed;
  j["success"] = r.metrics.success;
  j["convergence_s"] = optional_number(r.metrics.convergence_s);
  j["ate_m"] = optional_number(r.metrics.ate_m);
  j["ate_rad"] = optional_number(r.metrics.ate_rad);
  j["diverged_fraction"] = round_to(r.metrics.diverged_fraction, 6);
  j["estimates"] = r.metrics.estimates;
  j["trajectory"] = dir.empty() ? r.tum.generic_string() : r.tum.lexically_relative(dir).generic_string();
  return j;
}

std::string percent(const RunSummary& s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.0f%% (%zu/%zu)", 100.0 * s.success_rate(), s.successes, s.runs);
  return buf;
}

std::string ate_cell(const std::optional<double>& m, const std::optional<double>& rad) {
  if (!m) return "-";
  return format_number(m, 3) + " m / " + format_number(rad, 3) + " rad";
}

void header_row(std::ostringstream& out, const std::string& first, const EvaluationResult& r) {
  out << "| " << first << " |";
  for (const Method m : r.methods) out << ' ' << to_string(m) << " |";
  out << "\n|---|";
  for (size_t i = 0; i < r.methods.size(); ++i) out << "---|";
  out << '\n';
}

}  // namespace

Json optional_number(const std::optional<double>& value, int decimals) {
  return value ? Json(round_to(*value, decimals)) : Json(nullptr);
}

std::string format_number(const std::optional<double>& value, int decimals) {
  if (!value) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, *value);
  return buf;
}

Json evaluation_json(const EvaluationResult& result, const std::filesystem::path& report_dir) {
  Json j;
  j["format"] = kEvalReportFormat;
  j["version"] = kEvalReportVersion;
  j["map"] = result.map;
  j["parameters"] = parameters_json(result);
  j["logs"] = Json::array();
  for (const EvaluatedLog& l : result.logs) {
    j["logs"].push_back({{"name", l.name},
                         {"path", l.path.generic_string()},
                         {"records", l.truth.records},
                         {"ground_truth_records", l.truth.ground_truth.size()},
                         {"start_s", l.truth.span.start_s},
                         {"duration_s", round_to(l.truth.span.end_s - l.truth.span.start_s, 6)},
                         {"rooms", l.room_source}});
  }
  j["runs"] = Json::array();
  for (const EvaluatedRun& r : result.results) j["runs"].push_back(run_json(result, r, report_dir));
  j["methods"] = Json::array();
  for (const Method m : result.methods) {
    Json s = run_summary_json(summarize(select_runs(result, m)));
    const StableAte st = stable_ate(result, m);
    Json e{{"method", to_string(m)}, {"hierarchy", uses_rooms(m)}, {"semantics", uses_semantics(m)}};
    e.update(s);
    e["stable_logs"] = st.stable_logs;
    e["stable_ate_m"] = optional_number(st.ate_m);
    e["stable_ate_rad"] = optional_number(st.ate_rad);
    j["methods"].push_back(e);
  }
  j["per_log"] = Json::array();
  for (size_t l = 0; l < result.logs.size(); ++l) {
    for (const Method m : result.methods) {
      Json e{{"log", result.logs[l].name}, {"method", to_string(m)}};
      e.update(run_summary_json(summarize(select_runs(result, m, l))));
      j["per_log"].push_back(e);
    }
  }
  return j;
}

namespace {

void markdown_intro(std::ostringstream& out, const EvaluationResult& r) {
  const std::string mode = r.track_std              ? "tracking from each log's first ground-truth pose"
                           : r.localizer.initial_pose ? "tracking from the config's initial pose"
                                                      : "global localization";
  out << "# Localization evaluation\n\n"
      << "Map `" << r.map << "`, " << r.logs.size() << " log(s), " << r.runs << " run(s) per log and method, "
      << r.localizer.particles << " particles, seeds " << r.localizer.seed << ".."
      << r.localizer.seed + r.runs - 1 << ", " << mode << ". Metrics of Sec. IV-B: converged within "
      << r.metrics.max_translation_error_m << " m and " << format_number(r.metrics.max_yaw_error_rad, 4)
      << " rad; success = converged within the first " << 100 * r.metrics.convergence_deadline_fraction
      << "% of the log and diverged at most " << 100 * r.metrics.max_diverged_fraction
      << "% of the time after (docs/evaluation.md).\n\n";
}

// Tables III and IV: one row per log, one column per method.
void markdown_per_log(std::ostringstream& out, const EvaluationResult& r) {
  out << "## Success rate per sequence (Table III)\n\n";
  header_row(out, "Sequence", r);
  for (size_t l = 0; l < r.logs.size(); ++l) {
    out << "| " << r.logs[l].name << " |";
    for (const Method m : r.methods) out << ' ' << percent(summarize(select_runs(r, m, l))) << " |";
    out << '\n';
  }
  out << "\n## ATE after convergence per sequence, successful runs (Table IV)\n\n";
  header_row(out, "Sequence", r);
  for (size_t l = 0; l < r.logs.size(); ++l) {
    out << "| " << r.logs[l].name << " |";
    for (const Method m : r.methods) {
      const RunSummary s = summarize(select_runs(r, m, l));
      out << ' ' << ate_cell(s.mean_ate_m, s.mean_ate_rad) << " |";
    }
    out << '\n';
  }
}

// Table V: the ablation.
void markdown_methods(std::ostringstream& out, const EvaluationResult& r) {
  out << "\n## Methods (Table V)\n\n| Method | Hierarchy | Semantics | Success | ATE (# of stable sequences) "
         "| "
         "ATE (# of successful runs) | Convergence time |\n|---|---|---|---|---|---|---|\n";
  for (const Method m : r.methods) {
    const RunSummary s = summarize(select_runs(r, m));
    const StableAte st = stable_ate(r, m);
    out << "| " << to_string(m) << " | " << (uses_rooms(m) ? "yes" : "no") << " | "
        << (uses_semantics(m) ? "yes" : "no") << " | " << percent(s) << " | "
        << ate_cell(st.ate_m, st.ate_rad) << " (" << st.stable_logs << ") | "
        << ate_cell(s.mean_ate_m, s.mean_ate_rad) << " (" << s.successes << ") | "
        << format_number(s.mean_convergence_s, 1) << (s.mean_convergence_s ? " s" : "") << " |\n";
  }
}

// Table VI: when tracking, the paper reports the error of every run, not only of the successful
// ones (a run whose estimate drifts 0.4 m off fails Sec. IV-B's rule but still has an ATE).
void markdown_tracking(std::ostringstream& out, const EvaluationResult& r) {
  if (!r.track_std && !r.localizer.initial_pose) return;
  const auto mean_ate = [&](Method m, std::optional<size_t> log) -> std::string {
    double sum_m = 0.0, sum_rad = 0.0;
    size_t n = 0;
    for (const EvaluatedRun* run : select_runs(r, m, log)) {
      if (!run->metrics.ate_m) continue;
      sum_m += *run->metrics.ate_m;
      sum_rad += run->metrics.ate_rad.value_or(0.0);
      ++n;
    }
    if (n == 0) return "-";
    return ate_cell(sum_m / static_cast<double>(n), sum_rad / static_cast<double>(n)) + " (" +
           std::to_string(n) + ")";
  };
  out << "\n## Tracking ATE per sequence, all runs (Table VI)\n\n"
         "The mean ATE from convergence on of every run that converged, successful or not (in brackets: "
         "how many runs).\n\n";
  header_row(out, "Sequence", r);
  for (size_t l = 0; l < r.logs.size(); ++l) {
    out << "| " << r.logs[l].name << " |";
    for (const Method m : r.methods) out << ' ' << mean_ate(m, l) << " |";
    out << '\n';
  }
  out << "| all |";
  for (const Method m : r.methods) out << ' ' << mean_ate(m, std::nullopt) << " |";
  out << '\n';
}

void markdown_runs(std::ostringstream& out, const EvaluationResult& r) {
  out << "\n## Runs\n\n| Log | Method | Run | Seed | Success | Convergence (s) | ATE (m) | ATE (rad) | "
         "Diverged |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const EvaluatedRun& run : r.results) {
    const RunMetrics& m = run.metrics;
    out << "| " << r.logs[run.log].name << " | " << to_string(run.method) << " | " << run.run << " | "
        << run.seed << " | " << (m.success ? "yes" : "no") << " | " << format_number(m.convergence_s, 2)
        << " | " << format_number(m.ate_m, 3) << " | " << format_number(m.ate_rad, 3) << " | "
        << format_number(100 * m.diverged_fraction, 2) << "% |\n";
  }
  out << "\nRoom classifiers (hmcl, hsmcl):\n\n";
  for (const EvaluatedLog& l : r.logs) {
    out << "- " << l.name << ": " << (l.room_source.empty() ? "not used" : l.room_source) << '\n';
  }
}

}  // namespace

Json evaluation_timings_json(const EvaluationResult& result) {
  Json j;
  j["format"] = kEvalTimingsFormat;
  j["version"] = 1;
  double total_s = 0.0;
  j["runs"] = Json::array();
  for (const EvaluatedRun& r : result.results) {
    j["runs"].push_back({{"log", result.logs[r.log].name},
                         {"method", to_string(r.method)},
                         {"run", r.run},
                         {"wall_s", round_to(r.wall_s, 3)}});
    total_s += r.wall_s;
  }
  j["total_wall_s"] = round_to(total_s, 3);
  return j;
}

std::string evaluation_markdown(const EvaluationResult& result) {
  std::ostringstream out;
  markdown_intro(out, result);
  markdown_per_log(out, result);
  markdown_methods(out, result);
  markdown_tracking(out, result);
  markdown_runs(out, result);
  return out.str();
}

void write_evaluation_report(const EvaluationResult& result, const SemanticMap& map,
                             const std::filesystem::path& report_dir) {
  std::filesystem::create_directories(report_dir);
  const Json doc = evaluation_json(result, report_dir);
  const std::string text = dump_canonical(doc);
  require_schema(doc, "eval-report.schema.json", (report_dir / "report.json").string(), text);
  write_file_atomic(report_dir / "report.json", text);
  write_file_atomic(report_dir / "report.md", evaluation_markdown(result));
  const Json timings = evaluation_timings_json(result);
  const std::string timings_text = dump_canonical(timings);
  require_schema(timings, "eval-timings.schema.json", (report_dir / "timings.json").string(), timings_text);
  write_file_atomic(report_dir / "timings.json", timings_text);
  for (size_t l = 0; l < result.logs.size(); ++l) {
    const std::string& name = result.logs[l].name;
    write_png(report_dir / ("trajectories-" + name + ".png"), plot_trajectories(map, result, l));
    write_png(report_dir / ("error-" + name + ".png"), plot_errors(result, l));
  }
  write_png(report_dir / "success.png", plot_success(result));
}

}  // namespace floorcue
