#pragma once

#include <filesystem>
#include <vector>

#include "core/localization/localizer_config.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue {

// `floorcue calibrate`: the localizer's odometry noise and beam-end sigma fitted to logs with
// ground truth, so that nobody has to tune AMCL-style alphas by hand.
//
// Motion: the odometry is cut into the chunks the localizer draws noise for (d_xy / d_theta
// of odometry, Table II). For each chunk, the odometry increment u and the ground-truth
// increment g (both in the frame of the chunk's start) give the omni model's errors: along
// and sideways to u's direction of travel, and in rotation. Their variances are the model's,
//   rotation  alpha1 r^2 + alpha2 t^2 + floor_r^2
//   along     alpha3 t^2 + alpha4 r^2 + floor_t^2
//   strafe    alpha5 t^2 + alpha4 r^2 + floor_t^2
// (t = |u_xy|, r = u_yaw), and the alphas are their maximum-likelihood estimate under
// zero-mean Gaussian errors, found by the fixed-point iteration for variance components
// (each step multiplies alpha_j by sum_i x_ij e_i^2 / v_i^2 over sum_i x_ij / v_i, which
// keeps it non-negative and never lowers the likelihood).
//
// Beam-end: at the true pose of every LiDAR update (the localizer's gating), the truncated
// distances of the beam ends to the nearest obstacle. The model scores a scan by
// N exp(-m / (2 sigma^2)) with m the scan's mean squared distance (Eq. 1 and 6), whose
// maximum-likelihood sigma is sqrt(mean over scans of m).
struct MotionSample {
  double t_m = 0.0;      // |u_xy|
  double r_rad = 0.0;    // u_yaw
  double along_m = 0.0;  // errors of the ground truth against the odometry
  double strafe_m = 0.0;
  double rot_rad = 0.0;
};

struct CalibrationData {
  std::vector<MotionSample> motion;
  std::vector<double> scan_mean_sq_m2;  // per LiDAR update at the true pose, truncated at r_max
  size_t beams = 0;
};

struct CalibrationResult {
  OmniMotionConfig omni;  // fitted alphas; the floor is the base config's
  double sigma_obs_m = 0.0;
  size_t motion_samples = 0;
  size_t scans = 0;
  size_t beams = 0;
  double rms_along_m = 0.0;  // of the samples, for the report
  double rms_strafe_m = 0.0;
  double rms_rot_rad = 0.0;
};

// The omni model's errors of the true increment `g` against the odometry increment `u` (both
// in the frame of the chunk's start).
[[nodiscard]] MotionSample motion_sample(const Pose2& u, const Pose2& g);

// Collects the samples of `logs` (ground truth needed; floorcue::Error naming the log
// otherwise). `base` gives the chunking (update), the beam selection (lidar) and the floor.
[[nodiscard]] CalibrationData collect_calibration_data(const SemanticMap& map, size_t level,
                                                       const std::vector<std::filesystem::path>& logs,
                                                       const LocalizerConfig& base);

// The maximum-likelihood alphas for `samples` with the given floor (each alpha starts at
// `start` and takes `iterations` steps).
[[nodiscard]] OmniMotionConfig fit_omni_alphas(const std::vector<MotionSample>& samples,
                                               MotionNoiseFloor floor, int iterations = 2000,
                                               double start = 0.01);

[[nodiscard]] CalibrationResult calibrate(const CalibrationData& data, const LocalizerConfig& base);

// `base` with the omni model, the fitted alphas and sigma_obs_m.
[[nodiscard]] LocalizerConfig calibrated_config(const LocalizerConfig& base, const CalibrationResult& result);

}  // namespace floorcue
