// floorcue calibrate: the localizer's odometry noise (alphas of the omni motion model) and
// beam-end sigma fitted to logs with ground truth (core/eval/calibration.hpp), with the
// tracking before and after.

#include <stdlib.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/evaluate_cmd.hpp"
#include "cli/map_input.hpp"
#include "cli/triple.hpp"
#include "core/common/atomic_write.hpp"
#include "core/common/error.hpp"
#include "core/common/json_text.hpp"
#include "core/eval/calibration.hpp"
#include "core/eval/runner.hpp"
#include "core/eval/summary.hpp"

namespace floorcue::cli {

namespace {

struct CalibrateOptions {
  std::string map;
  std::vector<std::string> logs;
  std::string output;
  std::string config;
  std::string level;
  size_t particles = 2000;
  uint64_t seed = 1;
  std::string track_std = "0.2,0.2,0.1";
  bool no_check = false;
  int threads = 0;
  bool quiet = false;
};

// A private folder for the tracking runs' trajectories, removed at the end.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "floorcue-calibrate-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw Error("cannot create a temporary folder in " + pattern);
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

struct Tracking {
  double ate_m = 0.0;  // RMSE over every run's estimates after convergence
  double lost = 0.0;   // mean time not converged after convergence
  int success = 0;
  int runs = 0;
};

Tracking track(const SemanticMap& map, const std::string& map_path,
               const std::vector<std::filesystem::path>& logs, const LocalizerConfig& config,
               const CalibrateOptions& o, size_t level, const char* label) {
  EvaluationOptions e;
  e.methods = {Method::kMcl};
  e.runs = 1;
  e.localizer = config;
  e.localizer.particles = o.particles;
  e.localizer.seed = o.seed;
  e.level = level;
  e.threads = o.threads;
  e.track_std = parse_triple(o.track_std, "--track");
  const ScratchDir dir;
  e.runs_dir = dir.path() / label;
  const EvaluationResult r = run_evaluation(map, map_path, logs, e);
  Tracking t;
  double sum_sq = 0.0;
  for (const EvaluatedRun& run : r.results) {
    ++t.runs;
    t.success += run.metrics.success ? 1 : 0;
    const double ate = run.metrics.ate_m.value_or(std::numeric_limits<double>::infinity());
    sum_sq += ate * ate;
    t.lost += run.metrics.convergence_s ? run.metrics.diverged_fraction : 1.0;
  }
  t.ate_m = std::sqrt(sum_sq / t.runs);
  t.lost /= t.runs;
  return t;
}

int run_calibrate(const CalibrateOptions& o) {
  const SemanticMap map = load_localization_map(o.map);
  const size_t level = level_index(map, o.level);
  const LocalizerConfig base = o.config.empty() ? LocalizerConfig{} : load_localizer_config(o.config);
  const std::vector<std::filesystem::path> logs(o.logs.begin(), o.logs.end());
  const CalibrationData data = collect_calibration_data(map, level, logs, base);
  const CalibrationResult result = calibrate(data, base);
  const LocalizerConfig fitted = calibrated_config(base, result);
  const OmniMotionConfig& a = result.omni;
  std::printf("samples:   %zu motion updates, %zu scans (%zu beams) at the true pose\n",
              result.motion_samples, result.scans, result.beams);
  std::printf("odometry:  rms error per update %.4f m along, %.4f m sideways, %.4f rad\n", result.rms_along_m,
              result.rms_strafe_m, result.rms_rot_rad);
  std::printf(
      "motion:    omni, alphas %.4g %.4g %.4g %.4g %.4g (rot<-rot, rot<-trans, trans<-trans, trans<-rot, "
      "strafe<-trans)\n",
      a.alpha1, a.alpha2, a.alpha3, a.alpha4, a.alpha5);
  std::printf("lidar:     sigma_obs_m %.4f (was %.4f)\n", result.sigma_obs_m,
              base.lidar.beam_end.sigma_obs_m);
  write_file_atomic(o.output, dump_canonical(to_json(fitted)));
  std::printf("wrote %s\n", o.output.c_str());
  if (o.no_check) return kExitOk;
  // Tracking from each log's first ground-truth pose, mcl, as `floorcue evaluate --track`.
  if (!o.quiet)
    std::cerr << "tracking the logs with the " << (o.config.empty() ? "default" : "given")
              << " and the calibrated configuration...\n";
  const Tracking before = track(map, o.map, logs, base, o, level, "before");
  const Tracking after = track(map, o.map, logs, fitted, o, level, "after");
  std::printf("tracking:  %-12s ATE %.3f m, lost %.1f %% of the time, %d/%d runs successful\n",
              o.config.empty() ? "defaults" : "given config", before.ate_m, 100 * before.lost, before.success,
              before.runs);
  std::printf("           %-12s ATE %.3f m, lost %.1f %% of the time, %d/%d runs successful\n", "calibrated",
              after.ate_m, 100 * after.lost, after.success, after.runs);
  return kExitOk;
}

void register_calibrate(CLI::App& app, Runner& run) {
  auto o = std::make_shared<CalibrateOptions>();
  CLI::App* sub = app.add_subcommand(
      "calibrate",
      "Fit the localizer's odometry noise (omni alphas, by maximum likelihood of the odometry against the "
      "ground truth) and beam-end sigma (from the residuals at the true pose) to logs with ground truth, "
      "and show the tracking before and after (docs/localizer.md)");
  sub->add_option("map", o->map,
                  "The map the logs were recorded in (native, MAPhisto folder or map_server YAML)")
      ->required();
  sub->add_option("logs", o->logs, "Logs with odometry, LiDAR and ground truth")->required();
  sub->add_option("-o,--output", o->output, "localizer.json to write: the base config with the fitted values")
      ->required();
  sub->add_option("--config", o->config, "Base localizer.json (default: the defaults)");
  sub->add_option("--level", o->level, "Level id (default: the first)");
  sub->add_option("--particles", o->particles, "Particles of the before/after tracking runs (default 2000)");
  sub->add_option("--seed", o->seed, "Seed of the tracking runs (default 1)");
  sub->add_option("--track", o->track_std,
                  "Initial std SX,SY,SYAW around the first ground-truth pose (default 0.2,0.2,0.1)");
  sub->add_option("--threads", o->threads, "Runs in parallel (default: all cores)");
  sub->add_flag("--no-check", o->no_check, "Only fit and write; skip the before/after tracking");
  sub->add_flag("-q,--quiet", o->quiet, "No notes on stderr");
  sub->callback([o, &run] { run = [o] { return run_calibrate(*o); }; });
}

}  // namespace

FLOORCUE_COMMAND(76, register_calibrate);

}  // namespace floorcue::cli
