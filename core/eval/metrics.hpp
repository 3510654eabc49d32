#pragma once

#include <numbers>
#include <optional>
#include <vector>

#include "core/common/pose2.hpp"
#include "core/log/log_records.hpp"
#include "core/log/tum_trajectory.hpp"

namespace floorcue {

// The evaluation metrics of the paper, Sec. IV-B: success rate and ATE after convergence.
struct MetricsConfig {
  double max_translation_error_m = 0.3;             // converged: within this radius (inclusive)
  double max_yaw_error_rad = std::numbers::pi / 4;  // ... and this |yaw error| (inclusive)
  double convergence_deadline_fraction = 0.95;      // converge within the first 95% of the log
  double max_diverged_fraction = 0.01;              // then not converged at most 1% of the time
};

// The log's time span: its first and last record.
struct TimeSpan {
  double start_s = 0.0;
  double end_s = 0.0;
};

// One estimate compared with the ground truth at its time.
struct PoseError {
  double t_s = 0.0;
  double translation_m = 0.0;
  double yaw_rad = 0.0;  // estimate - truth, wrapped to (-pi, pi]
  bool converged = false;
};

struct RunMetrics {
  bool success = false;
  std::optional<double> convergence_s;        // t_c - t_start; none = never converged
  std::optional<double> ate_m;                // translation RMSE over estimates with t >= t_c
  std::optional<double> ate_rad;              // mean |yaw error| over the same estimates
  double diverged_fraction = 0.0;             // time not converged in [t_c, t_end] / (t_end - t_c)
  size_t estimates = 0;                       // estimates inside the ground truth's time span
  std::optional<Pose2> truth_at_convergence;  // the ground-truth pose at t_c
};

// The ground truth linearly interpolated at `t_s` (yaw along the shorter arc); none outside
// the records' time span. `truth` is sorted by time, as a log is.
[[nodiscard]] std::optional<Pose2> interpolate_ground_truth(const std::vector<GroundTruthRecord>& truth,
                                                            double t_s);

// Every estimate inside the ground truth's time span against the interpolated ground truth;
// the others are left out.
[[nodiscard]] std::vector<PoseError> pose_errors(const std::vector<StampedPose>& estimate,
                                                 const std::vector<GroundTruthRecord>& truth,
                                                 const MetricsConfig& config = {});

// Sec. IV-B: convergence moment t_c = time of the first converged estimate; each estimate
// holds until the next one (the last until span.end_s). Success: t_c <= t_start + 95% of the
// span, and the time not converged within [t_c, t_end] is at most 1% of t_end - t_c.
[[nodiscard]] RunMetrics evaluate_trajectory(const std::vector<StampedPose>& estimate,
                                             const std::vector<GroundTruthRecord>& truth,
                                             const TimeSpan& span, const MetricsConfig& config = {});

}  // namespace floorcue
