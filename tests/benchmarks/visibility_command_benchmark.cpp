// `floorcue visibility build` as a whole command (issue 18: 1.27 s wall and 92 MB peak RSS on
// JMap against 0.56 s for the builder alone). Prints, over N runs, min and median of:
//   the whole command: wall time and peak RSS of a child process (wait4's ru_maxrss), and the
//     same for `floorcue --help` (process start: loading the shared libraries);
//   each phase in this process, as the command runs them: import (MAPhisto folder or native
//     map, floor plan images), build (VisibilityMap::build), write (save_visibility_cache),
//     with the growth of this process's peak RSS in each.
// Targets for the whole command: 0.8 s and 64 MB.
//
// Usage: visibility_command_benchmark [MAP] [--runs N] [--threads N] [--floorcue BINARY]
// MAP defaults to ../shared/data/hsmcl-jmap beside the checkout.

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "core/map/maphisto.hpp"
#include "core/map/native_format.hpp"
#include "core/visibility/visibility_cache.hpp"
#include "core/visibility/visibility_map.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

long status_kb(const std::string& key) {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key, 0) == 0) return std::stol(line.substr(key.size()));
  }
  return -1;
}

struct Series {
  std::vector<double> v;
  void add(double x) { v.push_back(x); }
  [[nodiscard]] double min() const { return *std::min_element(v.begin(), v.end()); }
  [[nodiscard]] double median() const {
    std::vector<double> s = v;
    std::sort(s.begin(), s.end());
    return s[s.size() / 2];
  }
};

// Wall seconds and peak RSS (MiB) of one child process; -1 when it failed.
std::pair<double, double> run_child(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::fflush(stdout);
  const auto start = Clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    if (std::freopen("/dev/null", "w", stdout) == nullptr ||
        std::freopen("/dev/null", "w", stderr) == nullptr)
      _exit(127);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  if (pid < 0 || wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return {-1, -1};
  }
  return {seconds_since(start), static_cast<double>(usage.ru_maxrss) / 1024.0};
}

floorcue::SemanticMap load(const fs::path& path) {
  if (floorcue::is_maphisto_path(path)) return floorcue::import_maphisto(path).map;
  return floorcue::load_semantic_map(path);
}

void print(const char* what, const Series& s, const char* unit, int decimals) {
  std::printf("  %-44s min %.*f %s, median %.*f %s\n", what, decimals, s.min(), unit, decimals, s.median(),
              unit);
}

}  // namespace

int main(int argc, char** argv) {
  fs::path map_path = fs::path(FLOORCUE_SHARED_DATA_DIR) / "hsmcl-jmap";
  std::string floorcue = FLOORCUE_CLI_BINARY;
  int runs = 7;
  int threads = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--runs" && i + 1 < argc) {
      runs = std::max(1, std::stoi(argv[++i]));
    } else if (a == "--threads" && i + 1 < argc) {
      threads = std::stoi(argv[++i]);
    } else if (a == "--floorcue" && i + 1 < argc) {
      floorcue = argv[++i];
    } else {
      map_path = a;
    }
  }
  if (!fs::exists(map_path)) {
    std::printf("%s not found\n", map_path.string().c_str());
    return 1;
  }
  const fs::path out =
      fs::temp_directory_path() / ("visibility_command_benchmark." + std::to_string(getpid()));
  std::printf("map: %s, %d runs, builder threads %d (0 = all cores), %u cores\n", map_path.string().c_str(),
              runs, threads, std::thread::hardware_concurrency());

  Series whole_s, whole_mb, start_s, start_mb;
  for (int r = 0; r < runs; ++r) {
    const auto [s, mb] = run_child({floorcue, "visibility", "build", map_path.string(), "-o", out.string(),
                                    "--threads", std::to_string(threads)});
    const auto [s0, mb0] = run_child({floorcue, "--help"});
    if (s < 0 || s0 < 0) {
      std::printf("%s failed\n", floorcue.c_str());
      return 1;
    }
    whole_s.add(s);
    whole_mb.add(mb);
    start_s.add(s0);
    start_mb.add(mb0);
  }
  std::printf("whole command (`floorcue visibility build`, child process; targets 0.8 s, 64 MB):\n");
  print("wall time", whole_s, "s", 3);
  print("peak RSS", whole_mb, "MiB", 1);
  print("process start (`floorcue --help`) wall", start_s, "s", 3);
  print("process start peak RSS", start_mb, "MiB", 1);

  // Peak RSS (VmHWM) after each phase of the first run: what the whole command's peak is made
  // of, this program's own start included. Later runs reuse freed memory, so only times count.
  Series import_s, build_s, write_s;
  double start_mib = 0, import_mib = 0, build_mib = 0, write_mib = 0;
  const auto hwm_mib = [] { return static_cast<double>(status_kb("VmHWM:")) / 1024.0; };
  const floorcue::VisibilityConfig config{.threads = threads};
  start_mib = hwm_mib();
  for (int r = 0; r < runs; ++r) {
    auto t = Clock::now();
    floorcue::SemanticMap map = load(map_path);
    import_s.add(seconds_since(t));
    if (r == 0) import_mib = hwm_mib();
    t = Clock::now();
    std::vector<floorcue::VisibilityMap> levels;
    for (size_t i = 0; i < map.levels.size(); ++i)
      levels.push_back(floorcue::VisibilityMap::build(map, i, config));
    build_s.add(seconds_since(t));
    if (r == 0) build_mib = hwm_mib();
    t = Clock::now();
    floorcue::save_visibility_cache(out, levels);
    write_s.add(seconds_since(t));
    if (r == 0) write_mib = hwm_mib();
  }
  std::printf("phases in this process:\n");
  print("import (map and floor plan images)", import_s, "s", 3);
  print("build (VisibilityMap::build, every level)", build_s, "s", 3);
  print("write (save_visibility_cache)", write_s, "s", 3);
  std::printf(
      "  peak RSS of this process, first run: %.1f MiB at start, %.1f after import, %.1f after build, "
      "%.1f after write\n",
      start_mib, import_mib, build_mib, write_mib);
  std::error_code ec;
  fs::remove(out, ec);
  return 0;
}
