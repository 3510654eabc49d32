#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/eval/runner.hpp"
#include "core/eval/summary.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue {

// `floorcue compare MAP_A MAP_B`: the same logs localized with both maps and the same seeds.
struct CompareOptions {
  EvaluationOptions evaluation;      // methods, runs, seeds, particles...; runs_dir is set per map
  std::filesystem::path output_dir;  // <output_dir>/a and /b receive each map's evaluation report
  // The verdict (docs/evaluation.md): a change is significant when the success rate moves by
  // at least this many percentage points, or else the mean ATE by at least this much.
  double min_success_change_pp = 5.0;
  double min_ate_change_m = 0.01;
};

struct MapUnderTest {
  const SemanticMap* map = nullptr;
  std::filesystem::path path;
};

// The runs of A and of B that fall in one group (all, one method, one room).
struct ComparisonRow {
  std::string label;
  RunSummary a;
  RunSummary b;
  [[nodiscard]] double success_change_pp() const { return 100.0 * (b.success_rate() - a.success_rate()); }
  [[nodiscard]] std::optional<double> ate_change_m() const;
  [[nodiscard]] std::optional<double> convergence_change_s() const;
};

struct Comparison {
  EvaluationResult a;
  EvaluationResult b;
  ComparisonRow overall;
  std::vector<ComparisonRow> methods;
  // Runs grouped by the room of MAP_B that holds the ground-truth pose at convergence
  // ("no room" when none does), then "never converged".
  std::vector<ComparisonRow> rooms;
  std::string verdict;
};

// Runs the evaluation with both maps on `logs` (any list of log paths: recorded or simulated)
// and compares. Writes each map's evaluation report into output_dir/a and output_dir/b.
[[nodiscard]] Comparison compare_maps(const MapUnderTest& map_a, const MapUnderTest& map_b,
                                      const std::vector<std::filesystem::path>& logs,
                                      const CompareOptions& options);

// The rows and the verdict of two evaluations of the same logs with the same seeds (MAP_A's in
// `a`, MAP_B's in `b`; MAP_B's rooms group the per-room rows). compare_maps and `compare merge`.
[[nodiscard]] Comparison compare_results(EvaluationResult a, EvaluationResult b, const SemanticMap& map_b,
                                         const CompareOptions& options);

// The verdict line for the overall row, e.g. "MAP_B localizes better: success +20 pp, ATE -0.030 m,
// convergence -4.1 s", or "no significant change: ...".
[[nodiscard]] std::string comparison_verdict(const ComparisonRow& overall, const CompareOptions& options);

[[nodiscard]] nlohmann::ordered_json comparison_json(const Comparison& comparison,
                                                     const CompareOptions& options);
[[nodiscard]] std::string comparison_markdown(const Comparison& comparison);
// compare.json and compare.md into options.output_dir, atomically.
void write_comparison_report(const Comparison& comparison, const CompareOptions& options);

}  // namespace floorcue
