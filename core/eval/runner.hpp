#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/eval/log_truth.hpp"
#include "core/eval/metrics.hpp"
#include "core/localization/localizer_config.hpp"
#include "core/localization/particle_set.hpp"
#include "core/log/tum_trajectory.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue {

// What `floorcue evaluate MAP LOG...` runs: every (log, method, run) through the localizer
// in global localization, each run scored with the metrics of Sec. IV-B.
struct EvaluationOptions {
  std::vector<Method> methods{Method::kMcl, Method::kHmcl, Method::kSmcl, Method::kHsmcl};
  int runs = 5;               // repetitions per log and method (the paper: 5)
  LocalizerConfig localizer;  // run r uses seed localizer.seed + r; threads is set to 1
  size_t level = 0;           // level of the map the logs were recorded on
  int threads = 0;            // runs in parallel; 0 = hardware concurrency. Results do not depend on it
  // A trained room classifier for hmcl / hsmcl; none = leave-one-log-out training from the
  // other logs' ground truth (no log judged by a classifier trained on itself).
  std::optional<std::filesystem::path> rooms;
  MetricsConfig metrics;
  // Tracking instead of global localization: every run starts around its log's first
  // ground-truth pose with this std (x m, y m, yaw rad); the config's initial_pose is unused.
  std::optional<Pose2> track_std;
  std::filesystem::path runs_dir;         // estimated trajectories go to <runs_dir>/<log>-<method>-<run>.tum
  std::filesystem::path visibility_file;  // visibility cache; "" = beside the map
  std::function<void(size_t done, size_t total)> on_progress;  // from worker threads, serialized
  std::function<void(const std::string& note)> on_note;        // what a user should know (stderr)
  // Per run, from its worker thread: replay progress and particle snapshots every
  // `particles_every_s` of log time (ReplayOptions). An exception thrown from either stops the
  // evaluation and propagates out of run_evaluation (the editor's Cancel).
  std::function<void(double fraction, double t_s)> on_replay_progress;
  std::function<void(double t_s, const ParticleSet& particles)> on_particles;
  double particles_every_s = 1.0;
  // Which of the planned runs to run (a shard, core/eval/shard.hpp): job j is the j-th run in
  // report order (log, method, run). None = every run.
  std::function<bool(size_t job)> run_job;
};

struct EvaluatedLog {
  std::filesystem::path path;
  std::string name;  // file stem, made unique among the logs
  LogTruth truth;
  std::string room_source;  // where hmcl / hsmcl got their classifier for this log
};

struct EvaluatedRun {
  size_t job = 0;  // index in the full plan of runs, in report order
  size_t log = 0;  // index into EvaluationResult::logs
  Method method = Method::kMcl;
  int run = 0;
  uint64_t seed = 0;
  RunMetrics metrics;
  double wall_s = 0.0;
  std::filesystem::path tum;
  std::vector<StampedPose> estimate;
};

struct EvaluationResult {
  std::string map;  // path as given
  size_t level = 0;
  std::vector<EvaluatedLog> logs;
  std::vector<Method> methods;
  int runs = 0;
  LocalizerConfig localizer;
  MetricsConfig metrics;
  std::optional<Pose2> track_std;  // as in EvaluationOptions
  std::vector<EvaluatedRun> results;  // ordered by log, method, run: the same on any thread count
  size_t planned_runs = 0;            // logs x methods x runs; results holds fewer only for a shard (run_job)
};

// Runs the evaluation. The visibility map is built (or read from the cache) once and shared
// read-only by every run. floorcue::Error for a log that cannot be read or has no ground truth.
[[nodiscard]] EvaluationResult run_evaluation(const SemanticMap& map, const std::filesystem::path& map_path,
                                              const std::vector<std::filesystem::path>& logs,
                                              const EvaluationOptions& options);

// The logs as an evaluation names them (file stems, made unique) with their ground truth (of
// the logs `read_truth` accepts; none = all). floorcue::Error for a log that cannot be read or
// has no ground truth.
[[nodiscard]] std::vector<EvaluatedLog> read_evaluated_logs(
    const std::vector<std::filesystem::path>& paths, const std::function<bool(size_t log)>& read_truth = {});

// Every (log, method, run) in report order, with its job index, seed (seed + run) and
// trajectory file <runs_dir>/<log>-<method>-<run>.tum.
[[nodiscard]] std::vector<EvaluatedRun> plan_runs(const std::vector<EvaluatedLog>& logs,
                                                  const std::vector<Method>& methods, int runs, uint64_t seed,
                                                  const std::filesystem::path& runs_dir);

// "mcl,hsmcl" -> methods; floorcue::Error for an unknown or repeated name.
[[nodiscard]] std::vector<Method> methods_from_list(const std::string& list);

}  // namespace floorcue
