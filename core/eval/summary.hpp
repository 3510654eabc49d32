#pragma once

#include <optional>
#include <vector>

#include "core/eval/runner.hpp"

namespace floorcue {

// Aggregates over a set of runs, as the paper reports them (Sec. IV-B, Tables III-V).
struct RunSummary {
  size_t runs = 0;
  size_t successes = 0;
  // Over the successful runs only (none when there is none): ATE after convergence and the
  // convergence time t_c - t_start.
  std::optional<double> mean_ate_m;
  std::optional<double> mean_ate_rad;
  std::optional<double> mean_convergence_s;
  [[nodiscard]] double success_rate() const {
    return runs > 0 ? static_cast<double>(successes) / static_cast<double>(runs) : 0.0;
  }
};

[[nodiscard]] RunSummary summarize(const std::vector<const EvaluatedRun*>& runs);

// The runs of one method and/or one log (none = all), in result order.
[[nodiscard]] std::vector<const EvaluatedRun*> select_runs(const EvaluationResult& result,
                                                           std::optional<Method> method = std::nullopt,
                                                           std::optional<size_t> log = std::nullopt);

// Table V's "ATE (# of stable sequences)": the mean ATE over the logs on which `method`
// succeeded in every run (the paper computes the ablation's ATE on those only).
struct StableAte {
  size_t stable_logs = 0;
  std::optional<double> ate_m;
  std::optional<double> ate_rad;
};
[[nodiscard]] StableAte stable_ate(const EvaluationResult& result, Method method);

}  // namespace floorcue
