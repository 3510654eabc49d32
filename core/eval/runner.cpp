#include "core/eval/runner.hpp"

#include <algorithm>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "core/common/error.hpp"
#include "core/common/parallel_for.hpp"
#include "core/localization/localization_map.hpp"
#include "core/localization/localizer.hpp"
#include "core/localization/replay.hpp"
#include "core/localization/room_training.hpp"
#include "core/log/log_reader.hpp"
#include "core/visibility/visibility_cache.hpp"
#include "core/visibility/visibility_map.hpp"

namespace floorcue {

namespace {

void note(const EvaluationOptions& o, const std::string& text) {
  if (o.on_note) o.on_note(text);
}

bool any_method(const EvaluationOptions& o, bool (*pred)(Method)) {
  return std::any_of(o.methods.begin(), o.methods.end(), pred);
}

// The level's visibility, once for all runs: from the cache when it matches, else built (and
// written back when the cache's folder is writable), as `floorcue localize` does.
BearingMasks shared_visibility(const SemanticMap& map, const std::filesystem::path& map_path,
                               const EvaluationOptions& o) {
  const std::filesystem::path file =
      o.visibility_file.empty() ? default_visibility_cache_path(map_path) : o.visibility_file;
  LocalizerVisibility v = load_localizer_visibility(map, o.level, o.localizer.semantic, file, o.threads);
  if (!v.from_cache) note(o, "visibility: built (" + v.rebuilt_because + ")");
  return std::move(v.masks);
}

// A classifier without samples: hmcl / hsmcl then find it unsure and initialise uniformly.
RoomClassifier empty_classifier(const SemanticMap& map) {
  RoomClassifier c;
  for (const ObjectClass& cls : map.classes) c.classes.push_back(cls.name);
  c.categories = map.categories;
  return c;
}

// One room classifier per log. Leave-one-log-out: the samples of every other log, each log's
// samples extracted once (train_room_classifier appends samples log by log, so merging the
// single-log classifiers in log order is training on the list).
std::vector<RoomClassifier> room_classifiers(const SemanticMap& map, std::vector<EvaluatedLog>& logs,
                                             const EvaluationOptions& o) {
  if (o.rooms) {
    const RoomClassifier given = load_room_classifier(*o.rooms);
    for (EvaluatedLog& l : logs) l.room_source = o.rooms->string();
    return std::vector<RoomClassifier>(logs.size(), given);
  }
  if (logs.size() < 2) {
    note(o, "warning: one log and no --rooms: hmcl and hsmcl initialise uniformly (no classifier to train)");
    logs[0].room_source = "none (uniform initialisation)";
    return {empty_classifier(map)};
  }
  note(o, "rooms: no --rooms given; each log's classifier is trained on the other " +
              std::to_string(logs.size() - 1) + " logs (leave-one-log-out)");
  RoomTrainingConfig tc;
  tc.detections = o.localizer.semantic.detections;
  std::vector<RoomClassifier> single;
  for (const EvaluatedLog& l : logs) {
    try {
      single.push_back(train_room_classifier(map, o.level, {l.path}, tc));
    } catch (const Error&) {  // no usable frame in this log: it contributes no samples
      single.push_back(empty_classifier(map));
    }
  }
  std::vector<RoomClassifier> out;
  for (size_t i = 0; i < logs.size(); ++i) {
    RoomClassifier c = empty_classifier(map);
    c.k = tc.k;
    for (size_t j = 0; j < logs.size(); ++j) {
      if (j != i) c.samples.insert(c.samples.end(), single[j].samples.begin(), single[j].samples.end());
    }
    logs[i].room_source = "trained on the other logs (" + std::to_string(c.samples.size()) + " samples)";
    if (c.samples.empty()) {
      note(o, "warning: no room training sample outside " + logs[i].name +
                  ": hmcl and hsmcl initialise uniformly there");
    }
    out.push_back(std::move(c));
  }
  return out;
}

struct Shared {
  const SemanticMap& map;
  const EvaluationOptions& options;
  const std::vector<EvaluatedLog>& logs;
  const BearingMasks* visibility;
  const std::vector<RoomClassifier>& rooms;
};

void run_one(const Shared& s, EvaluatedRun& r) {
  const EvaluatedLog& log = s.logs[r.log];
  LocalizerConfig config = s.options.localizer;
  config.method = r.method;
  config.seed = r.seed;
  config.threads = 1;  // the parallelism is across runs
  if (s.options.track_std) config.initial_pose = InitialPose{log.truth.ground_truth.front().pose, *s.options.track_std};
  LogReader reader(log.path);
  Localizer localizer(s.map, s.options.level, reader.header(), config,
                      uses_semantics(r.method) ? s.visibility : nullptr,
                      uses_rooms(r.method) ? &s.rooms[r.log] : nullptr);
  ReplayOptions ro;
  ro.tum_path = r.tum;
  ro.on_progress = s.options.on_replay_progress;
  ro.on_particles = s.options.on_particles;
  ro.particles_every_s = s.options.particles_every_s;
  const ReplaySummary summary = replay_log(reader, localizer, ro);
  r.wall_s = summary.wall_s;
  r.estimate = read_tum(r.tum);
  r.metrics = evaluate_trajectory(r.estimate, log.truth.ground_truth, log.truth.span, s.options.metrics);
}

}  // namespace

std::vector<EvaluatedLog> read_evaluated_logs(const std::vector<std::filesystem::path>& paths,
                                              const std::function<bool(size_t log)>& read_truth) {
  if (paths.empty()) throw Error("no log to evaluate");
  std::vector<EvaluatedLog> logs;
  std::set<std::string> names;
  for (const auto& p : paths) {
    EvaluatedLog l;
    l.path = p;
    if (!read_truth || read_truth(logs.size())) l.truth = read_log_truth(p);
    l.name = log_stem(p);
    for (int k = 2; names.count(l.name) > 0; ++k) l.name = log_stem(p) + "-" + std::to_string(k);
    names.insert(l.name);
    logs.push_back(std::move(l));
  }
  return logs;
}

std::vector<EvaluatedRun> plan_runs(const std::vector<EvaluatedLog>& logs, const std::vector<Method>& methods,
                                    int runs, uint64_t seed, const std::filesystem::path& runs_dir) {
  std::vector<EvaluatedRun> out;
  for (size_t l = 0; l < logs.size(); ++l) {
    for (const Method m : methods) {
      for (int r = 0; r < runs; ++r) {
        EvaluatedRun run;
        run.job = out.size();
        run.log = l;
        run.method = m;
        run.run = r;
        run.seed = seed + static_cast<uint64_t>(r);
        run.tum = runs_dir / (logs[l].name + "-" + to_string(m) + "-" + std::to_string(r) + ".tum");
        out.push_back(std::move(run));
      }
    }
  }
  return out;
}

std::vector<Method> methods_from_list(const std::string& list) {
  std::vector<Method> out;
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    const Method m = method_from_string(name);
    if (std::find(out.begin(), out.end(), m) != out.end()) throw Error("method " + name + " is listed twice");
    out.push_back(m);
  }
  if (out.empty()) throw Error("no method given (mcl, hmcl, smcl, hsmcl, tmcl, amcl)");
  return out;
}

EvaluationResult run_evaluation(const SemanticMap& map, const std::filesystem::path& map_path,
                                const std::vector<std::filesystem::path>& logs,
                                const EvaluationOptions& options) {
  if (options.runs < 1) throw Error("the number of runs must be at least 1");
  if (options.runs_dir.empty()) throw Error("no folder for the estimated trajectories (runs_dir)");
  if (options.methods.empty()) throw Error("no method to evaluate");
  if (options.level >= map.levels.size()) {
    throw Error("the map has no level " + std::to_string(options.level));
  }
  EvaluationResult result;
  result.map = map_path.string();
  result.level = options.level;
  result.methods = options.methods;
  result.runs = options.runs;
  result.localizer = options.localizer;
  result.localizer.threads = 1;
  result.metrics = options.metrics;
  result.track_std = options.track_std;
  if (options.track_std) result.localizer.initial_pose.reset();
  // A shard reads the ground truth of its own logs only (merge reads them all).
  result.logs = read_evaluated_logs(logs, [](size_t) { return false; });
  result.results =
      plan_runs(result.logs, options.methods, options.runs, options.localizer.seed, options.runs_dir);
  result.planned_runs = result.results.size();
  if (options.run_job) {
    std::erase_if(result.results, [&](const EvaluatedRun& r) { return !options.run_job(r.job); });
  }
  std::vector<bool> has_runs(result.logs.size(), !options.run_job);
  for (const EvaluatedRun& r : result.results) has_runs[r.log] = true;
  for (size_t l = 0; l < result.logs.size(); ++l) {
    if (has_runs[l]) result.logs[l].truth = read_log_truth(result.logs[l].path);
  }

  // A shard without a semantic run needs no visibility. The room classifiers are made in every
  // shard: each log's note on where its classifier came from is part of the report.
  std::optional<BearingMasks> visibility;
  const bool semantic_runs = std::any_of(result.results.begin(), result.results.end(),
                                         [](const EvaluatedRun& r) { return uses_semantics(r.method); });
  if (semantic_runs) visibility = shared_visibility(map, map_path, options);
  std::vector<RoomClassifier> rooms;
  if (any_method(options, uses_rooms)) rooms = room_classifiers(map, result.logs, options);

  std::filesystem::create_directories(options.runs_dir);
  const Shared shared{map, options, result.logs, visibility ? &*visibility : nullptr, rooms};
  const int threads = options.threads > 0
                          ? options.threads
                          : static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  std::mutex progress_mutex;
  size_t done = 0;
  if (options.on_progress) options.on_progress(0, result.results.size());
  parallel_for(result.results.size(), threads, [&](size_t i) {
    run_one(shared, result.results[i]);
    if (!options.on_progress) return;
    const std::lock_guard lock(progress_mutex);
    options.on_progress(++done, result.results.size());
  });
  return result;
}

}  // namespace floorcue
