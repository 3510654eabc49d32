// floorcue localize: HSMCL and its ablations replayed on a log (paper Sec. III, Table V).

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "cli/commands.hpp"
#include "cli/map_input.hpp"
#include "cli/progress_bar.hpp"
#include "cli/triple.hpp"
#include "core/common/error.hpp"
#include "core/localization/localization_map.hpp"
#include "core/localization/replay.hpp"
#include "core/visibility/visibility_cache.hpp"
#include "core/visibility/visibility_map.hpp"

namespace floorcue::cli {

namespace {

struct LocalizeOptions {
  std::string map;
  std::string log;
  std::string output;
  std::string method;
  size_t particles = 0;
  uint64_t seed = 0;
  int threads = 0;
  std::string config;
  std::string rooms;
  std::string initial_pose;
  std::string initial_std;
  std::string particles_out;
  double every_s = 1.0;
  std::string level;
  std::string visibility;
  bool quiet = false;
  // Which options were given (they override the config file).
  CLI::Option* method_opt = nullptr;
  CLI::Option* particles_opt = nullptr;
  CLI::Option* seed_opt = nullptr;
  CLI::Option* threads_opt = nullptr;
};

LocalizerConfig make_config(const LocalizeOptions& o) {
  LocalizerConfig c = o.config.empty() ? LocalizerConfig{} : load_localizer_config(o.config);
  if (o.method_opt->count() > 0) c.method = method_from_string(o.method);
  if (o.particles_opt->count() > 0) c.particles = o.particles;
  if (o.seed_opt->count() > 0) c.seed = o.seed;
  if (o.threads_opt->count() > 0) c.threads = o.threads;
  if (!o.initial_pose.empty()) {
    InitialPose init = c.initial_pose.value_or(InitialPose{});
    init.mean = parse_triple(o.initial_pose, "--initial-pose");
    if (!o.initial_std.empty()) init.stddev = parse_triple(o.initial_std, "--initial-std");
    c.initial_pose = init;
  } else if (!o.initial_std.empty()) {
    throw Error("--initial-std needs --initial-pose");
  }
  return c;
}

// The level's visibility, from the cache beside the map when it matches (else built, and
// written back when the folder is writable).
BearingMasks load_visibility(const SemanticMap& map, size_t level, const LocalizerConfig& c,
                             const LocalizeOptions& o, const std::string& map_path) {
  const std::filesystem::path file =
      o.visibility.empty() ? default_visibility_cache_path(map_path) : std::filesystem::path(o.visibility);
  LocalizerVisibility v = load_localizer_visibility(map, level, c.semantic, file, c.threads);
  if (!o.quiet && !v.from_cache) std::cerr << "visibility: built (" << v.rebuilt_because << ")\n";
  return std::move(v.masks);
}

void print_summary(const ReplaySummary& s, const Localizer& loc, const LocalizeOptions& o) {
  const LocalizerStats& st = loc.stats();
  std::printf("method:          %s, %zu particles, seed %llu, %d thread(s)\n", to_string(loc.config().method),
              loc.config().particles, static_cast<unsigned long long>(loc.config().seed),
              std::max(1, loc.config().threads));
  std::printf("log:             %zu records, %.3f s of data\n", s.records, s.log_duration_s());
  std::printf("wall time:       %.3f s (%.1fx real time)\n", s.wall_s, s.real_time_factor());
  std::printf("updates:         %zu lidar, %zu semantic, %zu resamplings, %zu particles injected\n",
              st.lidar_updates, st.semantic_updates, st.resamplings, st.injected_particles);
  if (st.particles_max > 0) {
    std::printf("particles used:  %zu to %zu, %.0f on average over the corrections%s\n", st.particles_min,
                st.particles_max, st.particles_mean(), loc.config().resampling.kld.enabled ? " (KLD-sampling)" : "");
  }
  std::printf("initialisation:  %s\n",
              st.initialization.empty() ? "none (never initialised)" : st.initialization.c_str());
  if (st.unknown_class_detections > 0) {
    std::printf("ignored:         %zu detections of classes not in the map\n", st.unknown_class_detections);
  }
  if (loc.initialized()) {
    const PoseEstimate& e = loc.estimate();
    std::printf("final estimate:  x = %.3f m, y = %.3f m, yaw = %.4f rad (std %.3f m, %.4f rad), %s\n",
                e.pose.x_m, e.pose.y_m, e.pose.yaw_rad, e.xy_std_m, e.yaw_std_rad,
                e.converged ? "converged" : "not converged");
  }
  std::printf("estimates:       %zu written to %s\n", s.estimates_written, o.output.c_str());
  if (!o.particles_out.empty())
    std::printf("particles:       %zu snapshots in %s\n", s.particle_snapshots, o.particles_out.c_str());
}

int run_localize(const LocalizeOptions& o) {
  const LocalizerConfig config = make_config(o);
  if (!(o.every_s >= 0.0)) throw Error("--every must be a non-negative number of seconds");
  const SemanticMap map = load_localization_map(o.map);
  const size_t level = level_index(map, o.level);
  std::optional<RoomClassifier> rooms;
  if (!o.rooms.empty()) rooms = load_room_classifier(o.rooms);
  std::optional<BearingMasks> visibility;
  if (uses_semantics(config.method)) visibility = load_visibility(map, level, config, o, o.map);
  LogReader reader(o.log);
  Localizer localizer(map, level, reader.header(), config, visibility ? &*visibility : nullptr,
                      rooms ? &*rooms : nullptr);
  ProgressBar bar(!o.quiet && ::isatty(STDERR_FILENO) != 0);
  ReplayOptions ro;
  ro.tum_path = o.output;
  if (!o.particles_out.empty()) ro.particles_path = o.particles_out;
  ro.particles_every_s = o.every_s;
  ro.on_progress = [&](double fraction, double t_s) { bar.show(fraction, t_s); };
  const ReplaySummary summary = replay_log(reader, localizer, ro);
  bar.done();
  print_summary(summary, localizer, o);
  return kExitOk;
}

void register_localize(CLI::App& app, Runner& run) {
  auto o = std::make_shared<LocalizeOptions>();
  CLI::App* sub = app.add_subcommand("localize",
                                     "Replay a sensor log through the localizer (HSMCL or an ablation) and "
                                     "write the pose estimates as a TUM "
                                     "trajectory (docs/localizer.md)");
  sub->add_option("map", o->map, "A map (NAME.floorcue.json), a MAPhisto folder, or a map_server YAML")
      ->required();
  sub->add_option("log", o->log, "A log (.jsonl or .jsonl.gz, ../shared/spec/log-format-v1.md)")->required();
  sub->add_option("-o,--output", o->output, "Estimated trajectory, TUM format (one line per filter update)")
      ->required();
  o->method_opt =
      sub->add_option("--method", o->method, "mcl, hmcl, smcl, hsmcl, tmcl or amcl (default: the config's, hsmcl)");
  o->particles_opt = sub->add_option("--particles", o->particles, "Number of particles (default 10000)");
  o->seed_opt = sub->add_option("--seed", o->seed, "Random seed (default 1): same seed, same output");
  o->threads_opt =
      sub->add_option("--threads", o->threads, "Threads (default 1); the output does not depend on it");
  sub->add_option("--config", o->config, "localizer.json (schemas/localizer-config.schema.json)");
  sub->add_option("--rooms", o->rooms, "Room classifier from `floorcue train-rooms` (hmcl, hsmcl)");
  sub->add_option("--initial-pose", o->initial_pose,
                  "X,Y,YAW: track from this pose instead of localizing globally");
  sub->add_option("--initial-std", o->initial_std,
                  "SX,SY,SYAW: spread around --initial-pose (default 0.5,0.5,0.2)");
  sub->add_option("--particles-out", o->particles_out,
                  "Particle snapshots, JSON Lines (schemas/log-particles.schema.json)");
  sub->add_option("--every", o->every_s, "Log seconds between particle snapshots (default 1.0)");
  sub->add_option("--level", o->level, "Level id to localize on (default: the first)");
  sub->add_option("--visibility", o->visibility, "Visibility cache file (default: beside the map)");
  sub->add_flag("-q,--quiet", o->quiet, "No progress bar or notes on stderr");
  sub->callback([o, &run] { run = [o] { return run_localize(*o); }; });
}

}  // namespace

FLOORCUE_COMMAND(70, register_localize);

}  // namespace floorcue::cli
