#include "core/eval/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace floorcue {

namespace {

// Thresholds are inclusive; this absorbs the rounding of differences such as 1.3 - 1.0, so
// that an error of exactly 0.3 m (or exactly 1% of the time) counts as within.
constexpr double kTolerance = 1e-9;

}  // namespace

std::optional<Pose2> interpolate_ground_truth(const std::vector<GroundTruthRecord>& truth, double t_s) {
  if (truth.empty() || t_s < truth.front().t_s || t_s > truth.back().t_s) return std::nullopt;
  // The first record at or after t_s.
  const auto after = std::lower_bound(truth.begin(), truth.end(), t_s,
                                      [](const GroundTruthRecord& r, double t) { return r.t_s < t; });
  if (after->t_s == t_s || after == truth.begin()) return after->pose;
  const GroundTruthRecord& a = *(after - 1);
  const GroundTruthRecord& b = *after;
  const double u = (t_s - a.t_s) / (b.t_s - a.t_s);
  return Pose2{a.pose.x_m + u * (b.pose.x_m - a.pose.x_m), a.pose.y_m + u * (b.pose.y_m - a.pose.y_m),
               wrap_angle(a.pose.yaw_rad + u * wrap_angle(b.pose.yaw_rad - a.pose.yaw_rad))};
}

std::vector<PoseError> pose_errors(const std::vector<StampedPose>& estimate,
                                   const std::vector<GroundTruthRecord>& truth, const MetricsConfig& config) {
  std::vector<PoseError> out;
  out.reserve(estimate.size());
  for (const StampedPose& e : estimate) {
    const std::optional<Pose2> gt = interpolate_ground_truth(truth, e.t_s);
    if (!gt) continue;
    PoseError p;
    p.t_s = e.t_s;
    p.translation_m = std::hypot(e.pose.x_m - gt->x_m, e.pose.y_m - gt->y_m);
    p.yaw_rad = wrap_angle(e.pose.yaw_rad - gt->yaw_rad);
    p.converged = p.translation_m <= config.max_translation_error_m + kTolerance &&
                  std::abs(p.yaw_rad) <= config.max_yaw_error_rad + kTolerance;
    out.push_back(p);
  }
  return out;
}

RunMetrics evaluate_trajectory(const std::vector<StampedPose>& estimate,
                               const std::vector<GroundTruthRecord>& truth, const TimeSpan& span,
                               const MetricsConfig& config) {
  RunMetrics m;
  const std::vector<PoseError> errors = pose_errors(estimate, truth, config);
  m.estimates = errors.size();
  const auto first =
      std::find_if(errors.begin(), errors.end(), [](const PoseError& e) { return e.converged; });
  if (first == errors.end()) return m;
  const double t_c = first->t_s;
  m.convergence_s = t_c - span.start_s;
  m.truth_at_convergence = interpolate_ground_truth(truth, t_c);

  // Time not converged from t_c on: each estimate holds until the next (the last until t_end).
  double diverged_s = 0.0;
  double sum_sq_m = 0.0;
  double sum_abs_rad = 0.0;
  for (auto it = first; it != errors.end(); ++it) {
    const double until_s = std::next(it) != errors.end() ? std::next(it)->t_s : span.end_s;
    if (!it->converged) diverged_s += std::max(0.0, std::min(until_s, span.end_s) - it->t_s);
    sum_sq_m += it->translation_m * it->translation_m;
    sum_abs_rad += std::abs(it->yaw_rad);
  }
  const auto n = static_cast<double>(errors.end() - first);
  m.ate_m = std::sqrt(sum_sq_m / n);
  m.ate_rad = sum_abs_rad / n;
  const double tracked_s = span.end_s - t_c;
  m.diverged_fraction = tracked_s > 0.0 ? diverged_s / tracked_s : 0.0;

  const double deadline_s = span.start_s + config.convergence_deadline_fraction * (span.end_s - span.start_s);
  const bool in_time = t_c <= deadline_s + kTolerance;
  const bool tracked = diverged_s <= config.max_diverged_fraction * tracked_s + kTolerance;
  m.success = in_time && tracked;
  return m;
}

}  // namespace floorcue
