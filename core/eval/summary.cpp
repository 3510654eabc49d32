#include "core/eval/summary.hpp"

namespace floorcue {

namespace {

struct Mean {
  double sum = 0.0;
  size_t n = 0;
  void add(const std::optional<double>& v) {
    if (!v) return;
    sum += *v;
    ++n;
  }
  [[nodiscard]] std::optional<double> value() const {
    if (n == 0) return std::nullopt;
    return sum / static_cast<double>(n);
  }
};

}  // namespace

RunSummary summarize(const std::vector<const EvaluatedRun*>& runs) {
  RunSummary s;
  Mean ate_m, ate_rad, convergence_s;
  for (const EvaluatedRun* r : runs) {
    ++s.runs;
    if (!r->metrics.success) continue;
    ++s.successes;
    ate_m.add(r->metrics.ate_m);
    ate_rad.add(r->metrics.ate_rad);
    convergence_s.add(r->metrics.convergence_s);
  }
  s.mean_ate_m = ate_m.value();
  s.mean_ate_rad = ate_rad.value();
  s.mean_convergence_s = convergence_s.value();
  return s;
}

std::vector<const EvaluatedRun*> select_runs(const EvaluationResult& result, std::optional<Method> method,
                                             std::optional<size_t> log) {
  std::vector<const EvaluatedRun*> out;
  for (const EvaluatedRun& r : result.results) {
    if ((!method || r.method == *method) && (!log || r.log == *log)) out.push_back(&r);
  }
  return out;
}

StableAte stable_ate(const EvaluationResult& result, Method method) {
  StableAte s;
  std::vector<const EvaluatedRun*> runs;
  for (size_t l = 0; l < result.logs.size(); ++l) {
    const std::vector<const EvaluatedRun*> on_log = select_runs(result, method, l);
    if (on_log.empty() || summarize(on_log).successes != on_log.size()) continue;
    ++s.stable_logs;
    runs.insert(runs.end(), on_log.begin(), on_log.end());
  }
  const RunSummary all = summarize(runs);
  s.ate_m = all.mean_ate_m;
  s.ate_rad = all.mean_ate_rad;
  return s;
}

}  // namespace floorcue
