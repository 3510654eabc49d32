// The localizer on five real robot runs (../shared/data/carmen: raw wheel odometry, real
// LiDAR, SLAM ground truth; issue 17). For every run: tracking from the first ground-truth
// pose and global localization (mcl, uniform start), scored with the metrics of Sec. IV-B.
//
//   carmen_benchmark [--config localizer.json] [--particles N] [--global-particles N]
//                    [--seeds K] [--runs csail,fhw,...] [--skip-global] [--data DIR]
//   carmen_benchmark --calibrate [--config base.json] [--runs ...] [--data DIR]
//
// Prints one table row per run and mode: success, ATE, time lost after convergence,
// convergence time, particles used (KLD-sampling) and wall time. With --calibrate (issue 26):
// per run, `floorcue calibrate`'s procedure on the whole run (then tracking the whole run) and
// on its first half (then tracking the second half), against the base config (the defaults).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "core/common/error.hpp"
#include "core/eval/calibration.hpp"
#include "core/eval/runner.hpp"
#include "core/localization/localization_map.hpp"
#include "core/localization/localizer.hpp"
#include "core/localization/replay.hpp"
#include "core/log/log_reader.hpp"
#include "core/log/tum_trajectory.hpp"

namespace fs = std::filesystem;
using namespace floorcue;

namespace {

struct Args {
  fs::path data = fs::path(FLOORCUE_SHARED_DATA_DIR) / "carmen";
  std::string config;
  size_t particles = 2000;
  size_t global_particles = 20000;
  int seeds = 1;
  bool skip_global = false;
  bool calibrate = false;
  std::vector<std::string> runs = {"csail", "freiburg-101", "fhw", "edmonton", "belgioioso"};
};

Args parse_args(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw Error(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--config") {
      a.config = value();
    } else if (arg == "--particles") {
      a.particles = std::stoul(value());
    } else if (arg == "--global-particles") {
      a.global_particles = std::stoul(value());
    } else if (arg == "--seeds") {
      a.seeds = std::stoi(value());
    } else if (arg == "--calibrate") {
      a.calibrate = true;
    } else if (arg == "--skip-global") {
      a.skip_global = true;
    } else if (arg == "--data") {
      a.data = value();
    } else if (arg == "--runs") {
      a.runs.clear();
      std::stringstream in(value());
      for (std::string r; std::getline(in, r, ',');) a.runs.push_back(r);
    } else {
      throw Error("unknown argument " + arg +
                  " (carmen_benchmark [--config F] [--particles N] [--global-particles N] [--seeds K] "
                  "[--runs a,b] [--skip-global] [--calibrate] [--data DIR])");
    }
  }
  return a;
}

struct Row {
  RunMetrics metrics;
  double wall_s = 0.0;
  LocalizerStats stats;
};

Row run_one(const SemanticMap& map, const fs::path& log, LocalizerConfig config, const LogTruth& truth,
            const fs::path& tum) {
  LogReader reader(log);
  Localizer localizer(map, 0, reader.header(), config);
  ReplayOptions ro;
  ro.tum_path = tum;
  const auto t0 = std::chrono::steady_clock::now();
  (void)replay_log(reader, localizer, ro);
  Row row;
  row.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  row.metrics = evaluate_trajectory(read_tum(tum), truth.ground_truth, truth.span);
  row.stats = localizer.stats();
  return row;
}

std::string score(const TrackingScore& t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f | %.1f", t.ate_m, 100 * t.lost);
  return buf;
}

// One row: the base config against `floorcue calibrate`'s on the same log.
void calibrate_row(const std::string& run, const char* part, const SemanticMap& map, const fs::path& map_path,
                   const fs::path& fit_on, const fs::path& track_on, const LocalizerConfig& base,
                   const fs::path& tmp) {
  const TrackingSettings t;
  const auto t0 = std::chrono::steady_clock::now();
  const CalibrationReport r = calibrate_by_tracking(map, map_path, {fit_on}, base, t, tmp / "scratch");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const TrackingScore before = fit_on == track_on ? r.base : track_logs(map, map_path, {track_on}, base, t);
  const TrackingScore after = track_logs(map, map_path, {track_on}, r.config, t);
  std::string kept = r.kept_base_motion && r.kept_base_sigma ? "both (exit 1)"
                     : r.kept_base_motion                    ? "motion"
                     : r.kept_base_sigma                     ? "sigma"
                                                             : "-";
  std::printf("| %s | %s | %s | %s | x%g | x%g | %.4f | %s | %.1f |\n", run.c_str(), part, score(before).c_str(),
              score(after).c_str(), r.alpha_factor, r.sigma_factor, r.config.lidar.beam_end.sigma_obs_m,
              kept.c_str(), wall);
  std::fflush(stdout);
}

std::string opt(const std::optional<double>& v, int decimals) {
  if (!v) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, *v);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const Args a = parse_args(argc, argv);
    if (!fs::exists(a.data)) {
      std::printf("carmen_benchmark: %s not found; nothing to measure\n", a.data.c_str());
      return 0;
    }
    const LocalizerConfig base = a.config.empty() ? LocalizerConfig{} : load_localizer_config(a.config);
    const fs::path tmp = fs::temp_directory_path() / ("floorcue-carmen-" + std::to_string(::getpid()));
    fs::create_directories(tmp);
    if (a.calibrate) {
      std::printf(
          "| run | calibrated on, tracked on | base: ATE m | lost %% | calibrated: ATE m | lost %% | alphas | sigma "
          "| sigma_obs_m | kept from base | calibrate wall s |\n");
      std::printf("|---|---|---:|---:|---:|---:|---|---|---:|---|---:|\n");
      for (const std::string& run : a.runs) {
        const fs::path dir = a.data / run;
        const SemanticMap map = semantic_map_from_map_server(dir / "map.yaml");
        split_at_middle(dir / "log.jsonl.gz", tmp / "first.jsonl", tmp / "second.jsonl");
        calibrate_row(run, "whole, whole", map, dir / "map.yaml", dir / "log.jsonl.gz", dir / "log.jsonl.gz", base,
                      tmp);
        calibrate_row(run, "first half, second half", map, dir / "map.yaml", tmp / "first.jsonl",
                      tmp / "second.jsonl", base, tmp);
      }
      fs::remove_all(tmp);
      return 0;
    }
    std::printf(
        "| run | mode | seed | success | ATE m | lost %% | convergence s | particles min/mean/max | wall s "
        "|\n");
    std::printf("|---|---|---|---|---:|---:|---:|---|---:|\n");
    for (const std::string& run : a.runs) {
      const fs::path dir = a.data / run;
      const SemanticMap map = semantic_map_from_map_server(dir / "map.yaml");
      const LogTruth truth = read_log_truth(dir / "log.jsonl.gz");
      for (const bool global : {false, true}) {
        if (global && a.skip_global) continue;
        for (int s = 0; s < a.seeds; ++s) {
          LocalizerConfig c = base;
          c.method = Method::kMcl;
          c.seed = base.seed + static_cast<uint64_t>(s);
          c.threads = 2;
          c.particles = global ? a.global_particles : a.particles;
          if (!global) c.initial_pose = InitialPose{truth.ground_truth.front().pose, {0.2, 0.2, 0.1}};
          const Row r = run_one(map, dir / "log.jsonl.gz", c, truth, tmp / (run + ".tum"));
          std::printf("| %s | %s | %llu | %s | %s | %.1f | %s | %zu/%.0f/%zu | %.1f |\n", run.c_str(),
                      global ? "global" : "tracking", static_cast<unsigned long long>(c.seed),
                      r.metrics.success ? "yes" : "no", opt(r.metrics.ate_m, 3).c_str(),
                      100 * (r.metrics.convergence_s ? r.metrics.diverged_fraction : 1.0),
                      opt(r.metrics.convergence_s, 1).c_str(), r.stats.particles_min,
                      r.stats.particles_mean(), r.stats.particles_max, r.wall_s);
          std::fflush(stdout);
        }
      }
    }
    fs::remove_all(tmp);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "carmen_benchmark: %s\n", e.what());
    return 2;
  }
}
