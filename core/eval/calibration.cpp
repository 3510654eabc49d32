#include "core/eval/calibration.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include "core/common/error.hpp"
#include "core/common/overloaded.hpp"
#include "core/eval/log_truth.hpp"
#include "core/eval/metrics.hpp"
#include "core/localization/beam_end_model.hpp"
#include "core/localization/lidar_scan.hpp"
#include "core/log/log_reader.hpp"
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
  const double sigma = beam_end.config().sigma_obs_m;
  const double log_norm = -std::log(std::sqrt(2.0 * std::numbers::pi) * sigma);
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
                // likelihood = N exp(-m / (2 sigma^2)): m, the mean squared truncated distance.
                const double m =
                    -2.0 * sigma * sigma * (std::log(beam_end.likelihood(*pose, ends)) - log_norm);
                out.scan_mean_sq_m2.push_back(std::max(0.0, m));
                out.beams += ends.size();
              }
            },
            [](const auto&) {},
        },
        *record);
  }
}

// One step of the variance-components fixed point for the samples' (x, e^2) over the given
// alphas; `x(i, j)` is the coefficient of alpha j in sample i's variance.
template <size_t J, class X, class E, class C>
void fixed_point_step(size_t n, std::array<double, J>& alpha, X x, E e2, C constant) {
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
  const BeamEndModel beam_end(lidar_obstacle_grid(map, lv, base.lidar.obstacle_margin_m),
                              base.lidar.beam_end);
  CalibrationData data;
  for (const std::filesystem::path& log : logs) collect_log(log, base, beam_end, data);
  if (data.motion.empty())
    throw Error("the logs have no odometry with ground truth to calibrate the motion on");
  if (data.scan_mean_sq_m2.empty()) throw Error("the logs have no LiDAR scan with ground truth");
  return data;
}

OmniMotionConfig fit_omni_alphas(const std::vector<MotionSample>& s, MotionNoiseFloor floor, int iterations,
                                 double start) {
  const double fr2 = floor.rotation_rad * floor.rotation_rad;
  const double ft2 = floor.translation_m * floor.translation_m;
  const size_t n = s.size();
  // Rotation: alpha1 (r^2), alpha2 (t^2).
  std::array<double, 2> rot{start, start};
  // Translation: alpha3 (t^2 along), alpha4 (r^2 along and strafe), alpha5 (t^2 strafe); the
  // samples are the along errors (i < n) and then the strafe errors.
  std::array<double, 3> trans{start, start, start};
  for (int it = 0; it < iterations; ++it) {
    fixed_point_step(
        n, rot, [&](size_t i, size_t j) { return j == 0 ? s[i].r_rad * s[i].r_rad : s[i].t_m * s[i].t_m; },
        [&](size_t i) { return s[i].rot_rad * s[i].rot_rad; }, [&](size_t) { return fr2; });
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
        [&](size_t) { return ft2; });
  }
  OmniMotionConfig c;
  c.alpha1 = rot[0], c.alpha2 = rot[1], c.alpha3 = trans[0], c.alpha4 = trans[1], c.alpha5 = trans[2];
  c.floor = floor;
  return c;
}

CalibrationResult calibrate(const CalibrationData& data, const LocalizerConfig& base) {
  CalibrationResult r;
  r.omni = fit_omni_alphas(data.motion, base.motion.floor);
  double m = 0.0;
  for (double v : data.scan_mean_sq_m2) m += v;
  r.sigma_obs_m = std::sqrt(m / static_cast<double>(data.scan_mean_sq_m2.size()));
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

LocalizerConfig calibrated_config(const LocalizerConfig& base, const CalibrationResult& result) {
  LocalizerConfig c = base;
  c.motion.model = MotionModelKind::kOmni;
  c.motion.omni = result.omni;
  c.lidar.beam_end.sigma_obs_m = result.sigma_obs_m;
  return c;
}

}  // namespace floorcue
