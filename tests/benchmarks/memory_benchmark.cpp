// Memory over long work (issue 8, "Nothing lost"): peak RSS of the localizer and of the editor's
// localization preview must not grow with the log's length beyond the output they keep.
//
// Simulates logs of 10 min, 1 h and 2 h on maps/demo-office (seed 1, gzip, in a temporary
// folder), then runs each step in a fresh process (this program re-executed), so that every
// peak is that step's own:
//   simulate   sim::simulate_to_file, as `floorcue simulate` and the preview do
//   localize   replay_log into a TUM file, as `floorcue localize` does (smcl, 2000 particles)
//   preview    run_evaluation with one method and one run, as the editor's preview does; it
//              keeps the estimate and the ground truth in memory (its output)
// and prints the child's peak RSS (VmHWM) next to the size of the output it keeps in memory.
// Usage: memory_benchmark [--quick] [--particles N]   (--quick: 1, 5 and 10 minute logs)
// Prints its figures; it is not a test.

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "core/eval/runner.hpp"
#include "core/localization/localization_map.hpp"
#include "core/localization/localizer.hpp"
#include "core/localization/replay.hpp"
#include "core/log/log_reader.hpp"
#include "core/map/native_format.hpp"
#include "core/sim/simulator.hpp"

extern char** environ;

namespace floorcue {
namespace {

namespace fs = std::filesystem;

const fs::path kMap = fs::path(FLOORCUE_SOURCE_DIR) / "maps/demo-office/demo-office.floorcue.json";

LocalizerConfig config(size_t particles) {
  LocalizerConfig c;
  c.method = Method::kSmcl;
  c.particles = particles;
  c.seed = 1;
  c.threads = 1;
  return c;
}

// This process's peak resident set (VmHWM, KiB): set to zero by exec, so a re-executed child's
// figure is its own (wait4's ru_maxrss is not: it keeps the high-water mark from before exec).
long peak_rss_kib() {
  long kib = 0;
  if (FILE* f = std::fopen("/proc/self/status", "r")) {
    char line[256];
    while (std::fgets(line, sizeof line, f) != nullptr) {
      if (std::sscanf(line, "VmHWM: %ld kB", &kib) == 1) break;
    }
    std::fclose(f);
  }
  return kib;
}

// The children. Each prints one line: "<peak RSS KiB> <kept output bytes> <records or poses> <wall s>".
int child_simulate(const fs::path& log, double duration_s) {
  const auto t0 = std::chrono::steady_clock::now();
  const SemanticMap map = load_semantic_map(kMap);
  sim::SimulationConfig sc;
  sc.seed = 1;
  sc.duration_s = duration_s;
  // A random route; the simulator extends it until it outlasts the log.
  const sim::SimulationSummary s = sim::simulate_to_file(map, sc, log);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%ld %zu %zu %.1f\n", peak_rss_kib(), size_t{0}, s.records, wall_s);
  return 0;
}

int child_localize(const fs::path& log, const fs::path& visibility, const fs::path& tum, size_t particles) {
  const SemanticMap map = load_semantic_map(kMap);
  const LocalizerConfig c = config(particles);
  const BearingMasks masks = load_localizer_visibility(map, 0, c.semantic, visibility, 1).masks;
  LogReader reader(log);
  Localizer localizer(map, 0, reader.header(), c, &masks, nullptr);
  ReplayOptions ro;
  ro.tum_path = tum;
  const ReplaySummary s = replay_log(reader, localizer, ro);
  std::printf("%ld %zu %zu %.1f\n", peak_rss_kib(), size_t{0}, s.estimates_written, s.wall_s);
  return 0;
}

int child_preview(const fs::path& log, const fs::path& visibility, const fs::path& runs, size_t particles) {
  const auto t0 = std::chrono::steady_clock::now();
  const SemanticMap map = load_semantic_map(kMap);
  EvaluationOptions o;  // as editor/document/preview_runner.cpp sets them
  o.methods = {Method::kSmcl};
  o.runs = 1;
  o.localizer = config(particles);
  o.threads = 1;
  o.runs_dir = runs;
  o.visibility_file = visibility;
  o.particles_every_s = 0.5;
  size_t shown = 0;
  o.on_particles = [&shown](double, const ParticleSet& set) { shown += set.size() > 0 ? 1 : 0; };
  const EvaluationResult r = run_evaluation(map, kMap, {log}, o);
  const size_t poses = r.results.front().estimate.size();
  const size_t truth = r.logs.front().truth.ground_truth.size();
  const size_t kept = poses * sizeof(StampedPose) + truth * sizeof(GroundTruthRecord);
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%ld %zu %zu %.1f\n", peak_rss_kib(), kept, poses, wall_s);
  return 0;
}

struct ChildResult {
  std::string out;
};

// Runs this program again with `args`; its stdout line and its own peak RSS.
ChildResult run_child(const std::vector<std::string>& args) {
  const fs::path out_file =
      fs::temp_directory_path() / ("memory_benchmark." + std::to_string(::getpid()) + ".out");
  std::vector<std::string> all = {"/proc/self/exe"};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  pid_t pid = 0;
  ChildResult r;
  if (posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv.data(), environ) != 0) {
    std::perror("posix_spawn");
    std::exit(1);
  }
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "child %s failed\n", args.front().c_str());
    std::exit(1);
  }
  if (FILE* f = std::fopen(out_file.c_str(), "r")) {
    char line[256] = {};
    if (std::fgets(line, sizeof line, f) != nullptr) r.out = line;
    std::fclose(f);
  }
  fs::remove(out_file);
  return r;
}

void print_row(const char* step, double minutes, const ChildResult& r, const char* what) {
  long peak_kib = 0;
  size_t kept = 0;
  size_t count = 0;
  double wall_s = 0;
  std::sscanf(r.out.c_str(), "%ld %zu %zu %lf", &peak_kib, &kept, &count, &wall_s);
  std::printf("%-9s %6.0f min  peak RSS %8.1f MiB  kept output %7.2f MiB  %9zu %-8s %7.1f s\n", step, minutes,
              static_cast<double>(peak_kib) / 1024.0, static_cast<double>(kept) / (1024.0 * 1024.0), count,
              what, wall_s);
  std::fflush(stdout);
}

int run(bool quick, size_t particles) {
  const std::vector<double> minutes =
      quick ? std::vector<double>{1, 5, 10} : std::vector<double>{10, 60, 120};
  const fs::path dir = fs::temp_directory_path() / ("floorcue-memory-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path visibility = dir / "demo-office.visibility";
  {  // the visibility cache, built once here so that no child's peak includes building it
    const SemanticMap map = load_semantic_map(kMap);
    (void)load_localizer_visibility(map, 0, config(particles).semantic, visibility, 2);
  }
  const std::string n = std::to_string(particles);
  std::printf("maps/demo-office, smcl, %zu particles, 1 thread; logs in %s\n", particles, dir.c_str());
  for (const double m : minutes) {
    const std::string log = (dir / ("log-" + std::to_string(static_cast<int>(m)) + "min.jsonl.gz")).string();
    print_row("simulate", m, run_child({"--child-simulate", log, std::to_string(m * 60.0)}), "records");
    std::printf("%-9s %6.0f min  log %.1f MiB (gzip)\n", "", m,
                static_cast<double>(fs::file_size(log)) / (1024.0 * 1024.0));
    print_row("localize", m,
              run_child({"--child-localize", log, visibility.string(), (dir / "est.tum").string(), n}),
              "poses");
    print_row("preview", m,
              run_child({"--child-preview", log, visibility.string(), (dir / "runs").string(), n}), "poses");
    fs::remove(log);
  }
  fs::remove_all(dir);
  return 0;
}

}  // namespace
}  // namespace floorcue

int main(int argc, char** argv) {
  try {
    if (argc >= 2 && std::strcmp(argv[1], "--child-simulate") == 0 && argc == 4) {
      return floorcue::child_simulate(argv[2], std::atof(argv[3]));
    }
    if (argc >= 2 && std::strcmp(argv[1], "--child-localize") == 0 && argc == 6) {
      return floorcue::child_localize(argv[2], argv[3], argv[4], std::strtoull(argv[5], nullptr, 10));
    }
    if (argc >= 2 && std::strcmp(argv[1], "--child-preview") == 0 && argc == 6) {
      return floorcue::child_preview(argv[2], argv[3], argv[4], std::strtoull(argv[5], nullptr, 10));
    }
    bool quick = false;
    size_t particles = 2000;
    for (int i = 1; i < argc; ++i) {
      if (std::strcmp(argv[i], "--quick") == 0) {
        quick = true;
      } else if (std::strcmp(argv[i], "--particles") == 0 && i + 1 < argc) {
        particles = std::strtoull(argv[++i], nullptr, 10);
      } else {
        std::fprintf(stderr, "usage: memory_benchmark [--quick] [--particles N]\n");
        return 2;
      }
    }
    return floorcue::run(quick, particles);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "memory_benchmark: %s\n", e.what());
    return 1;
  }
}
