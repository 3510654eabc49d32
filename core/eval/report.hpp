#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/eval/runner.hpp"
#include "core/eval/summary.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue {

inline constexpr const char* kEvalReportFormat = "floorcue-eval-report";
// Version 2: the wall-clock times moved to timings.json, so that report.json and report.md are
// the same bytes for the same inputs, however and wherever the runs ran.
inline constexpr int kEvalReportVersion = 2;
inline constexpr const char* kEvalTimingsFormat = "floorcue-eval-timings";

// report.json (schemas/eval-report.schema.json): parameters, logs, every run, aggregates per
// method and per (log, method). Undefined values (no convergence, no successful run) are
// null. Trajectory paths are written relative to `report_dir`. No wall-clock time: the same
// inputs give the same bytes (one process, several threads, or shards merged).
[[nodiscard]] nlohmann::ordered_json evaluation_json(const EvaluationResult& result,
                                                     const std::filesystem::path& report_dir);

// report.md: the paper's Table III (success per sequence and method), Table IV (ATE per
// sequence), Table V (the ablation), then every run.
[[nodiscard]] std::string evaluation_markdown(const EvaluationResult& result);

// timings.json (schemas/eval-timings.schema.json): each run's wall-clock time and their sum, the
// only part of a report that differs between two evaluations of the same inputs.
[[nodiscard]] nlohmann::ordered_json evaluation_timings_json(const EvaluationResult& result);

// Writes report.json, report.md, timings.json and the plots (trajectories-<log>.png, error-<log>.png,
// success.png) into `report_dir`, each file atomically. Used by `floorcue evaluate` and the editor.
void write_evaluation_report(const EvaluationResult& result, const SemanticMap& map,
                             const std::filesystem::path& report_dir);

// {"runs", "successes", "success_rate", "mean_ate_m", "mean_ate_rad", "mean_convergence_s"}.
[[nodiscard]] nlohmann::ordered_json run_summary_json(const RunSummary& summary);
// The "parameters" object of report.json: methods, runs, particles, seed, metrics, localizer.
[[nodiscard]] nlohmann::ordered_json parameters_json(const EvaluationResult& result);

// JSON null for an undefined value, else the number (rounded to `decimals`).
[[nodiscard]] nlohmann::ordered_json optional_number(const std::optional<double>& value, int decimals = 6);
// "1.234" with `decimals` places, "-" for an undefined value.
[[nodiscard]] std::string format_number(const std::optional<double>& value, int decimals);

}  // namespace floorcue
