#include "core/eval/calibration.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <thread>

#include "core/common/error.hpp"
#include "core/common/overloaded.hpp"
#include "core/common/parallel_for.hpp"
#include "core/common/temp_dir.hpp"
#include "core/eval/log_truth.hpp"
#include "core/eval/metrics.hpp"
#include "core/eval/runner.hpp"
#include "core/localization/beam_end_model.hpp"
#include "core/localization/lidar_scan.hpp"
#include "core/log/log_reader.hpp"
#include "core/log/log_span.hpp"
#include "core/map/lidar_obstacles.hpp"

namespace floorcue {

namespace {

void collect_log(const std::filesystem::path& path, const LocalizerConfig& base, const BeamEndModel& beam_end,
                 CalibrationData& out) {
  const LogTruth truth = read_log_truth(path);
  const std::vector<GroundTruthRecord>& gt = truth.ground_truth;
  LogReader reader(path);
  ScanAssembler assembler(reader.header());
  std::optional<Pose2> chunk_start_odom;
  double chunk_start_t = 0.0;
  std::optional<Pose2> last_odom;
  std::optional<Pose2> odom_at_last_lidar;
  while (const std::optional<LogRecord> record = reader.next()) {
    std::visit(
        Overloaded{
            [&](const OdomRecord& r) {
              last_odom = r.pose;
              if (!chunk_start_odom) {
                chunk_start_odom = r.pose;
                chunk_start_t = r.t_s;
                return;
              }
              const Pose2 u = between(*chunk_start_odom, r.pose);
              if (!base.update.moved_enough(u)) return;
              const std::optional<Pose2> a = interpolate_ground_truth(gt, chunk_start_t);
              const std::optional<Pose2> b = interpolate_ground_truth(gt, r.t_s);
              if (a && b) out.motion.push_back(motion_sample(u, between(*a, *b)));
              chunk_start_odom = r.pose;
              chunk_start_t = r.t_s;
            },
            [&](const ScanRecord& r) {
              for (const MergedScan& scan : assembler.add(r)) {
                const Pose2 odom_now = last_odom.value_or(Pose2{});
                if (odom_at_last_lidar && !base.update.moved_enough(between(*odom_at_last_lidar, odom_now)))
                  continue;
                const std::optional<Pose2> pose = interpolate_ground_truth(gt, scan.t_s);
                if (!pose) continue;
                odom_at_last_lidar = odom_now;
                const BeamEnds ends = subsample_beams(scan.ends, base.lidar.max_beams);
                if (ends.size() == 0) continue;
                // likelihood = N exp(-d^2 / (2 sigma^2)) per beam, d the truncated distance.
                const double c = std::cos(pose->yaw_rad), sn = std::sin(pose->yaw_rad);
                double sum_sq = 0.0;
                for (size_t k = 0; k < ends.size(); ++k) {
                  const auto bx = static_cast<double>(ends.x_m[k]), by = static_cast<double>(ends.y_m[k]);
                  const double x = pose->x_m + c * bx - sn * by;
                  const double y = pose->y_m + sn * bx + c * by;
                  const double d = beam_end.truncated_distance_m(x, y);
                  sum_sq += d * d;
                  out.beam_distance_m.push_back(static_cast<float>(d));
                }
                out.scan_mean_sq_m2.push_back(sum_sq / static_cast<double>(ends.size()));
                out.beams += ends.size();
              }
            },
            [](const auto&) {},
        },
        *record);
  }
}

// One step of the variance-components fixed point for the samples' (x, e^2) over the given
// alphas; `x(i, j)` is the coefficient of alpha j in sample i's variance. The prior adds
// `prior_weight` pseudo-samples per alpha j with variance alpha_j alone and squared error
// prior[j] (none when the weight is 0).
template <size_t J, class X, class E, class C>
void fixed_point_step(size_t n, std::array<double, J>& alpha, X x, E e2, C constant,
                      const std::array<double, J>& prior, double prior_weight) {
  std::array<double, J> num{}, den{};
  for (size_t i = 0; i < n; ++i) {
    double v = constant(i);
    for (size_t j = 0; j < J; ++j) v += alpha[j] * x(i, j);
    v = std::max(v, 1e-12);
    for (size_t j = 0; j < J; ++j) {
      num[j] += x(i, j) * e2(i) / (v * v);
      den[j] += x(i, j) / v;
    }
  }
  for (size_t j = 0; j < J; ++j) {
    if (prior_weight > 0.0) {
      const double v = std::max(alpha[j], 1e-12);
      num[j] += prior_weight * prior[j] / (v * v);
      den[j] += prior_weight / v;
    }
    if (den[j] > 0.0) alpha[j] *= num[j] / den[j];
  }
}

}  // namespace

MotionSample motion_sample(const Pose2& u, const Pose2& g) {
  MotionSample s;
  s.t_m = std::hypot(u.x_m, u.y_m);
  s.r_rad = u.yaw_rad;
  const double bearing = s.t_m < 1e-3 ? 0.0 : std::atan2(u.y_m, u.x_m);  // as OmniMotionModel
  const double c = std::cos(bearing), sn = std::sin(bearing);
  s.along_m = g.x_m * c + g.y_m * sn - s.t_m;
  s.strafe_m = -g.x_m * sn + g.y_m * c;
  s.rot_rad = wrap_angle(g.yaw_rad - u.yaw_rad);
  return s;
}

CalibrationData collect_calibration_data(const SemanticMap& map, size_t level,
                                         const std::vector<std::filesystem::path>& logs,
                                         const LocalizerConfig& base) {
  if (logs.empty()) throw Error("no log to calibrate on");
  if (level >= map.levels.size()) throw Error("the map has no level " + std::to_string(level));
  const Level& lv = map.levels[level];
  const OccupancyGrid grid = lidar_obstacle_grid(map, lv, base.lidar.obstacle_margin_m);
  const BeamEndModel beam_end(grid, base.lidar.beam_end);
  CalibrationData data;
  data.r_max_m = base.lidar.beam_end.r_max_m;
  data.cell_m = grid.resolution_m_per_px();
  for (const std::filesystem::path& log : logs) collect_log(log, base, beam_end, data);
  if (data.motion.empty())
    throw Error("the logs have no odometry with ground truth to calibrate the motion on");
  if (data.scan_mean_sq_m2.empty()) throw Error("the logs have no LiDAR scan with ground truth");
  return data;
}

std::array<double, 5> alphas_of(const OmniMotionConfig& c) {
  return {c.alpha1, c.alpha2, c.alpha3, c.alpha4, c.alpha5};
}

void set_alphas(OmniMotionConfig& c, const std::array<double, 5>& a) {
  c.alpha1 = a[0], c.alpha2 = a[1], c.alpha3 = a[2], c.alpha4 = a[3], c.alpha5 = a[4];
}

AlphaFit fit_omni_alphas(const std::vector<MotionSample>& s, MotionNoiseFloor floor, const AlphaPrior* prior,
                         int iterations, double start) {
  const double fr2 = floor.rotation_rad * floor.rotation_rad;
  const double ft2 = floor.translation_m * floor.translation_m;
  const size_t n = s.size();
  const double weight = prior ? prior->weight : 0.0;
  const double min_alpha = prior ? prior->min_alpha : 0.0;
  const std::array<double, 5> p = prior ? prior->alpha : std::array<double, 5>{};
  // Rotation: alpha1 (r^2), alpha2 (t^2).
  std::array<double, 2> rot{std::max(start, min_alpha), std::max(start, min_alpha)};
  // Translation: alpha3 (t^2 along), alpha4 (r^2 along and strafe), alpha5 (t^2 strafe); the
  // samples are the along errors (i < n) and then the strafe errors.
  std::array<double, 3> trans{rot[0], rot[0], rot[0]};
  for (int it = 0; it < iterations; ++it) {
    fixed_point_step(
        n, rot, [&](size_t i, size_t j) { return j == 0 ? s[i].r_rad * s[i].r_rad : s[i].t_m * s[i].t_m; },
        [&](size_t i) { return s[i].rot_rad * s[i].rot_rad; }, [&](size_t) { return fr2; },
        std::array<double, 2>{p[0], p[1]}, weight);
    fixed_point_step(
        2 * n, trans,
        [&](size_t i, size_t j) {
          const MotionSample& m = s[i % n];
          const bool along = i < n;
          if (j == 1) return m.r_rad * m.r_rad;
          return (j == 0) == along ? m.t_m * m.t_m : 0.0;
        },
        [&](size_t i) {
          const MotionSample& m = s[i % n];
          const double e = i < n ? m.along_m : m.strafe_m;
          return e * e;
        },
        [&](size_t) { return ft2; }, std::array<double, 3>{p[2], p[3], p[4]}, weight);
    for (double& a : rot) a = std::max(a, min_alpha);
    for (double& a : trans) a = std::max(a, min_alpha);
  }
  AlphaFit fit;
  set_alphas(fit.omni, {rot[0], rot[1], trans[0], trans[1], trans[2]});
  fit.omni.floor = floor;
  const std::array<double, 5> a = alphas_of(fit.omni);
  for (size_t j = 0; j < 5; ++j) fit.at_min[j] = min_alpha > 0.0 && a[j] <= min_alpha * (1.0 + 1e-9);
  return fit;
}

CalibrationResult calibrate(const CalibrationData& data, const LocalizerConfig& base) {
  CalibrationResult r;
  AlphaPrior prior;
  prior.alpha = alphas_of(base.motion.model == MotionModelKind::kOmni ? base.motion.omni : OmniMotionConfig{});
  const AlphaFit fit = fit_omni_alphas(data.motion, base.motion.floor, &prior);
  r.omni = fit.omni;
  r.alpha_at_min = fit.at_min;
  double m = 0.0;
  for (double v : data.scan_mean_sq_m2) m += v;
  r.sigma_ml_m = std::sqrt(m / static_cast<double>(data.scan_mean_sq_m2.size()));
  // Robust: the beams below r_max (a beam at r_max costs the same at every pose near it).
  double inlier_sq = 0.0;
  size_t inliers = 0;
  for (const float beam : data.beam_distance_m) {
    const auto d = static_cast<double>(beam);
    if (d >= 0.999 * data.r_max_m) continue;
    inlier_sq += d * d;
    ++inliers;
  }
  r.beams_at_r_max = data.beam_distance_m.empty()
                         ? 0.0
                         : 1.0 - static_cast<double>(inliers) / static_cast<double>(data.beam_distance_m.size());
  r.sigma_inliers_m =
      inliers > 0 ? std::sqrt(inlier_sq / static_cast<double>(inliers)) : base.lidar.beam_end.sigma_obs_m;
  r.sigma_obs_m = std::max(data.cell_m, r.sigma_inliers_m);
  r.motion_samples = data.motion.size();
  r.scans = data.scan_mean_sq_m2.size();
  r.beams = data.beams;
  for (const MotionSample& s : data.motion) {
    r.rms_along_m += s.along_m * s.along_m;
    r.rms_strafe_m += s.strafe_m * s.strafe_m;
    r.rms_rot_rad += s.rot_rad * s.rot_rad;
  }
  const auto n = static_cast<double>(data.motion.size());
  r.rms_along_m = std::sqrt(r.rms_along_m / n);
  r.rms_strafe_m = std::sqrt(r.rms_strafe_m / n);
  r.rms_rot_rad = std::sqrt(r.rms_rot_rad / n);
  return r;
}

LocalizerConfig calibrated_config(const LocalizerConfig& base, const CalibrationResult& result, double alpha_factor,
                                  double sigma_factor) {
  LocalizerConfig c = base;
  c.motion.model = MotionModelKind::kOmni;
  c.motion.omni = result.omni;
  std::array<double, 5> a = alphas_of(result.omni);
  for (double& v : a) v *= alpha_factor;
  set_alphas(c.motion.omni, a);
  c.lidar.beam_end.sigma_obs_m = result.sigma_obs_m * sigma_factor;
  return c;
}

bool tracks_better(const TrackingScore& a, const TrackingScore& b, double tolerance_m) {
  if (a.success != b.success) return a.success > b.success;
  return a.ate_m < b.ate_m - tolerance_m;
}

TrackingScore track_logs(const SemanticMap& map, const std::filesystem::path& map_path,
                         const std::vector<std::filesystem::path>& logs, const LocalizerConfig& config,
                         const TrackingSettings& settings) {
  EvaluationOptions e;
  e.methods = {Method::kMcl};
  e.runs = 1;
  e.localizer = config;
  e.localizer.particles = settings.particles;
  e.localizer.seed = settings.seed;
  e.level = settings.level;
  e.threads = settings.threads;
  e.track_std = settings.track_std;
  const TempDir dir("floorcue-track");
  e.runs_dir = dir.path();
  const EvaluationResult r = run_evaluation(map, map_path, logs, e);
  TrackingScore t;
  double sum_sq = 0.0;
  double lost = 0.0;
  for (const EvaluatedRun& run : r.results) {
    ++t.runs;
    t.success += run.metrics.success ? 1 : 0;
    const double ate = run.metrics.ate_m.value_or(std::numeric_limits<double>::infinity());
    sum_sq += ate * ate;
    lost += run.metrics.convergence_s ? run.metrics.diverged_fraction : 1.0;
  }
  if (t.runs > 0) {
    t.lost = lost / t.runs;
    t.ate_m = std::sqrt(sum_sq / t.runs);
  }
  return t;
}

void split_at_middle(const std::filesystem::path& log, const std::filesystem::path& first,
                     const std::filesystem::path& second) {
  const LogTruth truth = read_log_truth(log);
  const double mid = 0.5 * (truth.span.start_s + truth.span.end_s);
  (void)write_log_span(log, -std::numeric_limits<double>::infinity(), mid, first);
  (void)write_log_span(log, mid, std::numeric_limits<double>::infinity(), second);
}

CalibrationReport calibrate_by_tracking(const SemanticMap& map, const std::filesystem::path& map_path,
                                        const std::vector<std::filesystem::path>& logs, const LocalizerConfig& base,
                                        const TrackingSettings& tracking, const std::filesystem::path& scratch,
                                        const CalibrationSearchOptions& options) {
  auto progress = [&](const std::string& line) {
    if (options.on_progress) options.on_progress(line);
  };
  CalibrationReport report;
  report.fit = calibrate(collect_calibration_data(map, tracking.level, logs, base), base);
  if (options.on_fit) options.on_fit(report.fit);

  // 1. The inflation, chosen on held-back data.
  std::filesystem::create_directories(scratch);
  std::vector<std::filesystem::path> first, second;
  for (size_t i = 0; i < logs.size(); ++i) {
    const std::string stem = std::to_string(i) + "-" + log_stem(logs[i]);
    first.push_back(scratch / (stem + "-first.jsonl"));
    second.push_back(scratch / (stem + "-second.jsonl"));
    split_at_middle(logs[i], first.back(), second.back());
  }
  const CalibrationResult first_fit = calibrate(collect_calibration_data(map, tracking.level, first, base), base);
  for (double a : options.alpha_factors) {
    for (double f : options.sigma_factors) report.search.push_back({a, f, {}});
  }
  progress("choosing the inflation: " + std::to_string(report.search.size()) +
           " configurations fitted on the first halves, tracking the second halves");
  TrackingSettings one = tracking;
  one.threads = 1;  // the parallelism is across the candidates
  const int threads = tracking.threads > 0 ? tracking.threads
                                           : static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  parallel_for(report.search.size(), threads, [&](size_t i) {
    CalibrationCandidate& c = report.search[i];
    c.held_back = track_logs(map, map_path, second, calibrated_config(base, first_fit, c.alpha_factor, c.sigma_factor),
                             one);
  });
  const CalibrationCandidate* best = &report.search.front();
  for (const CalibrationCandidate& c : report.search) {
    if (tracks_better(c.held_back, best->held_back)) best = &c;
  }
  report.alpha_factor = best->alpha_factor;
  report.sigma_factor = best->sigma_factor;

  // 2 and 3. Fitted on the whole logs; the best of the four combinations on the whole logs.
  const LocalizerConfig fitted = calibrated_config(base, report.fit, report.alpha_factor, report.sigma_factor);
  LocalizerConfig motion_only = fitted;
  motion_only.lidar.beam_end.sigma_obs_m = base.lidar.beam_end.sigma_obs_m;
  LocalizerConfig sigma_only = base;
  sigma_only.lidar.beam_end.sigma_obs_m = fitted.lidar.beam_end.sigma_obs_m;
  progress("checking on the whole logs: the base config, the fitted one, and each with the other's sigma");
  const LocalizerConfig* configs[] = {&base, &fitted, &motion_only, &sigma_only};
  TrackingScore* scores[] = {&report.base, &report.fitted, &report.motion_only, &report.sigma_only};
  parallel_for(4, threads, [&](size_t i) { *scores[i] = track_logs(map, map_path, logs, *configs[i], one); });
  // The base wins ties: a change must earn its place.
  size_t chosen = 0;
  for (size_t i = 1; i < 4; ++i) {
    if (tracks_better(*scores[i], *scores[chosen], options.min_gain_m)) chosen = i;
  }
  report.config = *configs[chosen];
  report.kept_base_motion = chosen == 0 || chosen == 3;
  report.kept_base_sigma = chosen == 0 || chosen == 2;
  return report;
}

}  // namespace floorcue
