#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "core/localization/localizer_config.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue {

// `floorcue calibrate`: the localizer's odometry noise and beam-end sigma fitted to logs with
// ground truth, so that nobody has to tune AMCL-style alphas by hand, and then checked on the
// filter itself, so that calibrating never makes tracking worse (docs/localizer.md).
//
// Motion: the odometry is cut into the chunks the localizer draws noise for (d_xy / d_theta
// of odometry, Table II). For each chunk, the odometry increment u and the ground-truth
// increment g (both in the frame of the chunk's start) give the omni model's errors: along
// and sideways to u's direction of travel, and in rotation. Their variances are the model's,
//   rotation  alpha1 r^2 + alpha2 t^2 + floor_r^2
//   along     alpha3 t^2 + alpha4 r^2 + floor_t^2
//   strafe    alpha5 t^2 + alpha4 r^2 + floor_t^2
// (t = |u_xy|, r = u_yaw), and the alphas are their maximum-a-posteriori estimate under
// zero-mean Gaussian errors, found by the fixed-point iteration for variance components
// (each step multiplies alpha_j by sum_i x_ij e_i^2 / v_i^2 over sum_i x_ij / v_i, which
// keeps it non-negative and never lowers the objective). The prior is `weight` pseudo-chunks
// per alpha whose variance is that alpha alone and whose squared error is the prior's alpha
// (the base config's), so a component the data do not excite keeps a sensible value instead of
// decaying to an underflow; and no alpha goes below `min_alpha`.
//
// Beam-end: at the true pose of every LiDAR update (the localizer's gating and beam
// selection), each beam end's distance to the nearest obstacle, truncated at r_max. The
// model scores a scan by N exp(-m / (2 sigma^2)) with m the mean squared distance (Eq. 1 and
// 6). Beams at r_max hit what the map does not hold (people, clutter): the model already
// gives them one cost everywhere, and they would inflate sigma, so the robust sigma is the
// RMS of the other beams. It is not below one map cell: the distance transform does not
// resolve less.
//
// Neither estimate is what tracks best: a particle filter needs its noise inflated (a few
// hundred particles sample the motion noise coarsely; successive scans and the beams of one
// scan are correlated, where Eq. 6 and the filter treat them as independent evidence). So
// `calibrate_by_tracking` chooses the inflation by tracking held-back data, and keeps the base
// config's values wherever the fitted ones track worse.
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
  std::vector<float> beam_distance_m;   // every beam of those updates, truncated at r_max
  double r_max_m = 0.0;
  double cell_m = 0.0;  // the map's resolution
  size_t beams = 0;
};

// The omni alphas in Table-II order: alpha1 (rot<-rot), alpha2 (rot<-trans), alpha3
// (trans<-trans), alpha4 (trans<-rot), alpha5 (strafe<-trans).
[[nodiscard]] std::array<double, 5> alphas_of(const OmniMotionConfig& c);
void set_alphas(OmniMotionConfig& c, const std::array<double, 5>& a);

struct AlphaPrior {
  std::array<double, 5> alpha{0.0225, 0.0225, 0.0225, 0.0225, 0.0225};  // pulled towards
  double weight = 10.0;     // pseudo-chunks per alpha; 0 = maximum likelihood
  double min_alpha = 1e-4;  // (0.01 rad per rad, rad per m, m per m or m per rad)^2
};

struct AlphaFit {
  OmniMotionConfig omni;
  std::array<bool, 5> at_min{};  // the fit ended at min_alpha
};

struct CalibrationResult {
  OmniMotionConfig omni;  // fitted alphas; the floor is the base config's
  std::array<bool, 5> alpha_at_min{};
  double sigma_obs_m = 0.0;      // robust: sigma_inliers_m, at least one map cell
  double sigma_inliers_m = 0.0;  // RMS of the beams below r_max
  double sigma_ml_m = 0.0;       // sqrt(mean m) over every beam, for the report
  double beams_at_r_max = 0.0;  // fraction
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

// The alphas for `samples` with the given floor: maximum likelihood without a prior, else
// maximum a posteriori (each alpha starts at `start` and takes `iterations` steps).
[[nodiscard]] AlphaFit fit_omni_alphas(const std::vector<MotionSample>& samples, MotionNoiseFloor floor,
                                       const AlphaPrior* prior = nullptr, int iterations = 2000,
                                       double start = 0.01);

// The fit with the prior at the base config's omni alphas (the defaults' when its model is
// another one).
[[nodiscard]] CalibrationResult calibrate(const CalibrationData& data, const LocalizerConfig& base);

// `base` with the omni model, the fitted alphas times `alpha_factor` and sigma_obs_m times
// `sigma_factor`.
[[nodiscard]] LocalizerConfig calibrated_config(const LocalizerConfig& base, const CalibrationResult& result,
                                                double alpha_factor = 1.0, double sigma_factor = 1.0);

// Tracking as `floorcue evaluate --track` does it: mcl from each log's first ground-truth pose.
struct TrackingSettings {
  size_t particles = 2000;
  uint64_t seed = 1;
  Pose2 track_std{0.2, 0.2, 0.1};
  size_t level = 0;
  int threads = 0;  // 0 = all cores
};

struct TrackingScore {
  double ate_m = std::numeric_limits<double>::infinity();  // RMS over the logs; inf if one never converged
  double lost = 1.0;  // mean over the logs of the time not converged after convergence
  int success = 0;
  int runs = 0;
};

// a tracks better than b: more successful runs, or as many and an ATE lower by more than
// `tolerance_m`.
[[nodiscard]] bool tracks_better(const TrackingScore& a, const TrackingScore& b, double tolerance_m = 0.0);

[[nodiscard]] TrackingScore track_logs(const SemanticMap& map, const std::filesystem::path& map_path,
                                       const std::vector<std::filesystem::path>& logs,
                                       const LocalizerConfig& config, const TrackingSettings& settings);

// `log` cut at the middle of its ground truth's time span: the records before it into `first`,
// the others into `second` (floorcue::Error for a log without ground truth).
void split_at_middle(const std::filesystem::path& log, const std::filesystem::path& first,
                     const std::filesystem::path& second);

struct CalibrationCandidate {
  double alpha_factor = 1.0;
  double sigma_factor = 1.0;
  TrackingScore held_back;  // tracking the held-back halves
};

struct CalibrationReport {
  CalibrationResult fit;            // on the whole logs
  std::vector<CalibrationCandidate> search;  // the grid, fitted on the first halves
  double alpha_factor = 1.0;        // chosen
  double sigma_factor = 1.0;
  TrackingScore base;               // the whole logs, with the base config
  TrackingScore fitted;             // ... with the fitted motion and sigma
  TrackingScore motion_only;        // ... with the fitted motion and the base sigma
  TrackingScore sigma_only;         // ... with the base motion and the fitted sigma
  bool kept_base_motion = false;
  bool kept_base_sigma = false;
  LocalizerConfig config;  // what to write: the best of the four
  [[nodiscard]] bool improved() const { return !(kept_base_motion && kept_base_sigma); }
};

struct CalibrationSearchOptions {
  std::vector<double> alpha_factors{1.0, 2.0, 4.0, 8.0, 16.0};  // variance factors of the alphas
  std::vector<double> sigma_factors{1.0, 1.5, 2.0, 3.0};
  // A calibrated value replaces the base config's only when it tracks better by more than
  // this (a change must earn its place).
  double min_gain_m = 0.001;
  std::function<void(const std::string&)> on_progress;  // one line per stage (stderr)
  std::function<void(const CalibrationResult&)> on_fit;  // the fit on the whole logs, before the search
};

// The whole procedure of `floorcue calibrate`:
//  1. fit on the first half (in time) of every log, and track the second halves with every
//     (alpha factor, sigma factor) of the grid; the lowest ATE (most successes first) wins;
//  2. fit on the whole logs and apply the chosen factors;
//  3. track the whole logs with the base config, the fitted one, and each with the other's
//     sigma; the best of the four (by more than min_gain_m) is written, so the base config's motion or sigma stays where
//     the fitted one made tracking worse.
// `scratch` holds the halves (created; the caller removes it).
[[nodiscard]] CalibrationReport calibrate_by_tracking(const SemanticMap& map, const std::filesystem::path& map_path,
                                                      const std::vector<std::filesystem::path>& logs,
                                                      const LocalizerConfig& base, const TrackingSettings& tracking,
                                                      const std::filesystem::path& scratch,
                                                      const CalibrationSearchOptions& options = {});

}  // namespace floorcue
