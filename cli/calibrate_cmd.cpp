// floorcue calibrate: the localizer's odometry noise (alphas of the omni motion model) and
// beam-end sigma fitted to logs with ground truth, their inflation chosen by tracking held-back
// halves, and the base config's values kept where the fitted ones track worse
// (core/eval/calibration.hpp).

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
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
#include "core/common/temp_dir.hpp"
#include "core/eval/calibration.hpp"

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

const char* const kAlphaNames[] = {"alpha1 (rot<-rot)", "alpha2 (rot<-trans)", "alpha3 (trans<-trans)",
                                    "alpha4 (trans<-rot)", "alpha5 (strafe<-trans)"};

void print_score(const char* label, const TrackingScore& t) {
  std::printf("  %-30s ATE %.3f m, lost %5.1f %% of the time, %d/%d runs successful\n", label, t.ate_m,
              100 * t.lost, t.success, t.runs);
}

// The fit on the whole logs, as the first lines of the output.
void print_fit(const CalibrationResult& fit, const LocalizerConfig& base) {
  const OmniMotionConfig& a = fit.omni;
  std::printf("samples:   %zu motion updates, %zu scans (%zu beams) at the true pose\n", fit.motion_samples,
              fit.scans, fit.beams);
  std::printf("odometry:  rms error per update %.4f m along, %.4f m sideways, %.4f rad\n", fit.rms_along_m,
              fit.rms_strafe_m, fit.rms_rot_rad);
  std::printf(
      "motion:    omni, alphas %.4g %.4g %.4g %.4g %.4g (rot<-rot, rot<-trans, trans<-trans, trans<-rot, "
      "strafe<-trans)\n",
      a.alpha1, a.alpha2, a.alpha3, a.alpha4, a.alpha5);
  for (size_t j = 0; j < 5; ++j) {
    if (fit.alpha_at_min[j])
      std::printf("           %s is at its minimum: the logs show less of that noise than it allows\n",
                  kAlphaNames[j]);
  }
  std::printf("lidar:     sigma_obs_m %.4f: RMS %.4f of the beams below r_max%s (%.4f over every beam; %.1f %% at "
              "r_max); was %.4f\n",
              fit.sigma_obs_m, fit.sigma_inliers_m, fit.sigma_obs_m > fit.sigma_inliers_m ? ", raised to one map cell" : "",
              fit.sigma_ml_m, 100 * fit.beams_at_r_max, base.lidar.beam_end.sigma_obs_m);
}

int run_calibrate(const CalibrateOptions& o) {
  const SemanticMap map = load_localization_map(o.map);
  const size_t level = level_index(map, o.level);
  const LocalizerConfig base = o.config.empty() ? LocalizerConfig{} : load_localizer_config(o.config);
  const std::vector<std::filesystem::path> logs(o.logs.begin(), o.logs.end());
  if (o.no_check) {
    const CalibrationResult fit = calibrate(collect_calibration_data(map, level, logs, base), base);
    print_fit(fit, base);
    write_file_atomic(o.output, dump_canonical(to_json(calibrated_config(base, fit))));
    std::printf("wrote %s (the fitted values, not checked by tracking)\n", o.output.c_str());
    return kExitOk;
  }
  TrackingSettings tracking;
  tracking.particles = o.particles;
  tracking.seed = o.seed;
  tracking.track_std = parse_triple(o.track_std, "--track");
  tracking.level = level;
  tracking.threads = o.threads;
  CalibrationSearchOptions search;
  if (!o.quiet) search.on_progress = [](const std::string& line) { std::cerr << line << "...\n"; };
  search.on_fit = [&](const CalibrationResult& fit) {
    print_fit(fit, base);
    std::fflush(stdout);
  };
  const TempDir scratch("floorcue-calibrate");
  const CalibrationReport r = calibrate_by_tracking(map, o.map, logs, base, tracking, scratch.path(), search);
  std::printf("inflation: alphas x%g, sigma x%g, chosen by tracking the second halves (fitted on the first):\n",
              r.alpha_factor, r.sigma_factor);
  for (const CalibrationCandidate& c : r.search) {
    std::printf("  alphas x%-4g sigma x%-4g ATE %.3f m, lost %5.1f %%, %d/%d%s\n", c.alpha_factor,
                c.sigma_factor, c.held_back.ate_m, 100 * c.held_back.lost, c.held_back.success, c.held_back.runs,
                c.alpha_factor == r.alpha_factor && c.sigma_factor == r.sigma_factor ? "  <- chosen" : "");
  }
  std::printf("tracking the whole logs (mcl, %zu particles, seed %llu, from the first ground-truth pose):\n",
              o.particles, static_cast<unsigned long long>(o.seed));
  print_score(o.config.empty() ? "defaults" : "given config", r.base);
  const char* base_name = o.config.empty() ? "default" : "given config's";
  print_score("calibrated", r.fitted);
  print_score("calibrated motion, base sigma", r.motion_only);
  print_score("base motion, calibrated sigma", r.sigma_only);
  // What was kept, and the scores that decided it: the calibrated value against the base one,
  // each with the other parameter as chosen.
  auto kept = [&](const char* what, const TrackingScore& calibrated, const TrackingScore& base_value) {
    const std::string verdict = tracks_better(base_value, calibrated)
                                    ? "worse"
                                    : "no better by more than " + std::to_string(std::lround(1000 * search.min_gain_m)) +
                                          " mm";
    std::printf("kept:      the %s %s: the calibrated one tracks %s (ATE %.3f m against %.3f m, %d/%d against %d/%d "
                "successful)\n",
                base_name, what, verdict.c_str(),
                calibrated.ate_m, base_value.ate_m, calibrated.success, calibrated.runs, base_value.success,
                base_value.runs);
  };
  if (r.kept_base_motion)
    kept("motion noise", r.kept_base_sigma ? r.motion_only : r.fitted, r.kept_base_sigma ? r.base : r.sigma_only);
  if (r.kept_base_sigma)
    kept("sigma_obs_m", r.kept_base_motion ? r.sigma_only : r.fitted, r.kept_base_motion ? r.base : r.motion_only);
  write_file_atomic(o.output, dump_canonical(to_json(r.config)));
  if (!r.improved()) {
    std::printf("wrote %s: the %s values unchanged\n", o.output.c_str(), base_name);
    std::cerr << "calibrate: nothing could be improved: the " << base_name
              << " motion noise and sigma track these logs as well as any calibrated values (within "
              << 1000 * search.min_gain_m << " mm of ATE)\n";
    return kExitFindings;
  }
  std::printf("wrote %s\n", o.output.c_str());
  return kExitOk;
}

void register_calibrate(CLI::App& app, Runner& run) {
  auto o = std::make_shared<CalibrateOptions>();
  CLI::App* sub = app.add_subcommand(
      "calibrate",
      "Fit the localizer's odometry noise (omni alphas) and beam-end sigma to logs with ground truth, "
      "choose their inflation by tracking the logs' second halves with a fit on the first halves, and keep "
      "the base config's motion or sigma where the calibrated one tracks the logs worse. Exit 1 when "
      "nothing could be improved (the file then holds the base config). docs/localizer.md");
  sub->add_option("map", o->map,
                  "The map the logs were recorded in (native, MAPhisto folder or map_server YAML)")
      ->required();
  sub->add_option("logs", o->logs, "Logs with odometry, LiDAR and ground truth")->required();
  sub->add_option("-o,--output", o->output, "localizer.json to write: the base config with the calibrated values that track better")
      ->required();
  sub->add_option("--config", o->config, "Base localizer.json (default: the defaults)");
  sub->add_option("--level", o->level, "Level id (default: the first)");
  sub->add_option("--particles", o->particles, "Particles of the tracking runs (default 2000)");
  sub->add_option("--seed", o->seed, "Seed of the tracking runs (default 1)");
  sub->add_option("--track", o->track_std,
                  "Initial std SX,SY,SYAW around the first ground-truth pose (default 0.2,0.2,0.1)");
  sub->add_option("--threads", o->threads, "Tracking runs in parallel (default: all cores)");
  sub->add_flag("--no-check", o->no_check,
                "Only fit and write the fitted values: no inflation search, no check that they track better");
  sub->add_flag("-q,--quiet", o->quiet, "No notes on stderr");
  sub->callback([o, &run] { run = [o] { return run_calibrate(*o); }; });
}

}  // namespace

FLOORCUE_COMMAND(76, register_calibrate);

}  // namespace floorcue::cli
