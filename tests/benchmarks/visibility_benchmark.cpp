// Visibility map benchmark (issue 4). Prints, for this machine:
//   JMap full build: time and memory (targets 0.5 s, 10 MB; hsmcl's SemanticVisibility: 24 s, 161 MB)
//   one single-object incremental edit on JMap (target 50 ms)
//   the best_cosine query (target 20 ns)
//   a generated 4000 x 4000-cell level with 2,000 objects (targets 30 s, 1.5 GB)
//
// Usage: visibility_benchmark [--jmap DIR] [--skip-big] [--threads N]
// DIR defaults to ../shared/data/hsmcl-jmap beside the checkout. Memory is reported twice: the
// bytes the map holds (VisibilityMap::memory_bytes) and the growth of the process's peak
// resident set during the build (VmHWM after clearing it through /proc/self/clear_refs).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "core/map/maphisto.hpp"
#include "core/visibility/visibility_map.hpp"
#include "tests/core/visibility/synthetic_building.hpp"

namespace {

using floorcue::SemanticMap;
using floorcue::VisibilityConfig;
using floorcue::VisibilityMap;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// kB value of a /proc/self/status line such as "VmHWM:".
long status_kb(const std::string& key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind(key, 0) == 0) return std::stol(line.substr(key.size()));
  }
  return -1;
}

void reset_peak_rss() { std::ofstream("/proc/self/clear_refs") << "5"; }

struct BuildFigures {
  double seconds = 0;
  double held_mib = 0;
  double peak_growth_mib = 0;
};

BuildFigures measure_build(const SemanticMap& map, const VisibilityConfig& config, int runs,
                           VisibilityMap& out) {
  std::vector<double> times;
  BuildFigures f;
  for (int i = 0; i < runs; ++i) {
    out = VisibilityMap();
    reset_peak_rss();
    const long before_kb = status_kb("VmRSS:");
    const auto start = Clock::now();
    out = VisibilityMap::build(map, 0, config);
    times.push_back(seconds_since(start));
    f.peak_growth_mib =
        std::max(f.peak_growth_mib, static_cast<double>(status_kb("VmHWM:") - before_kb) / 1024.0);
  }
  std::sort(times.begin(), times.end());
  f.seconds = times[times.size() / 2];
  f.held_mib = static_cast<double>(out.memory_bytes()) / (1024.0 * 1024.0);
  return f;
}

void print_build(const char* what, const BuildFigures& f, const VisibilityMap& v) {
  std::printf("%s: %d x %d cells, %d bins, %d modelled classes\n", what, v.width_px(), v.height_px(),
              v.bins(), v.slots().slots());
  std::printf("  full build: %.3f s (median), map holds %.2f MiB, peak RSS growth during build %.2f MiB\n",
              f.seconds, f.held_mib, f.peak_growth_mib);
}

void bench_incremental(SemanticMap map, VisibilityMap vis, int threads) {
  std::mt19937_64 rng(17);
  std::vector<double> times;
  auto& objects = map.levels[0].objects;
  for (int i = 0; i < 20; ++i) {
    floorcue::Object& o = objects[rng() % objects.size()];
    const double dx = (static_cast<int>(rng() % 2) * 2 - 1) * 0.3;
    o.rect = {o.rect.x_min_m + dx, o.rect.y_min_m, o.rect.x_max_m + dx, o.rect.y_max_m};
    const auto start = Clock::now();
    (void)vis.update(map, 0, threads);
    times.push_back(seconds_since(start));
  }
  const bool equal = vis == VisibilityMap::build(map, 0, {.threads = threads});
  std::sort(times.begin(), times.end());
  std::printf(
      "  single-object edit (move 0.3 m), 20 edits: median %.1f ms, max %.1f ms; equals a full rebuild: %s\n",
      times[times.size() / 2] * 1e3, times.back() * 1e3, equal ? "yes" : "NO");
}

void bench_query(const SemanticMap& map, const VisibilityMap& vis) {
  const floorcue::OccupancyGrid& g = map.levels[0].floor_plan.grid;
  std::mt19937_64 rng(3);
  struct Query {
    int col, row, cls;
    double bearing;
  };
  std::vector<Query> queries;
  std::vector<int> modelled;
  for (int c = 0; c < vis.num_classes(); ++c) {
    if (vis.modelled(c)) modelled.push_back(c);
  }
  while (queries.size() < (1U << 20)) {
    const int col = static_cast<int>(rng() % static_cast<uint64_t>(g.width_px()));
    const int row = static_cast<int>(rng() % static_cast<uint64_t>(g.height_px()));
    if (!g.is_free(col, row)) continue;  // particles live in free space
    queries.push_back(
        {col, row, modelled[rng() % modelled.size()], std::uniform_real_distribution<double>(-4, 4)(rng)});
  }
  double sink = 0;
  const int rounds = 20;
  const auto start = Clock::now();
  for (int r = 0; r < rounds; ++r) {
    for (const Query& q : queries)
      sink += static_cast<double>(vis.best_cosine(q.col, q.row, q.cls, q.bearing));
  }
  const double ns = seconds_since(start) * 1e9 / (static_cast<double>(queries.size()) * rounds);
  std::printf("  best_cosine query: %.1f ns (random free cell, class and bearing; checksum %.0f)\n", ns,
              sink);
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path jmap = std::filesystem::path(FLOORCUE_SHARED_DATA_DIR) / "hsmcl-jmap";
  bool big = true;
  int threads = 2;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--jmap" && i + 1 < argc) jmap = argv[++i];
    if (a == "--skip-big") big = false;
    if (a == "--threads" && i + 1 < argc) threads = std::stoi(argv[++i]);
  }
  std::printf("threads: %d\n", threads);
  if (floorcue::is_maphisto_path(jmap)) {
    const SemanticMap map = floorcue::import_maphisto(jmap).map;
    VisibilityMap vis;
    const BuildFigures f = measure_build(map, {.threads = threads}, 5, vis);
    print_build("JMap", f, vis);
    bench_incremental(map, vis, threads);
    bench_query(map, vis);
  } else {
    std::printf("JMap: %s not found, skipped\n", jmap.string().c_str());
  }
  if (big) {
    const auto start = Clock::now();
    const SemanticMap map =
        floorcue::test::synthetic_building({.width_px = 4000, .height_px = 4000, .objects = 2000, .seed = 1});
    std::printf("generated 4000 x 4000 level with %zu objects in %.1f s\n", map.levels[0].objects.size(),
                seconds_since(start));
    VisibilityMap vis;
    const BuildFigures f = measure_build(map, {.threads = threads}, 1, vis);
    print_build("generated level", f, vis);
    bench_query(map, vis);
  }
  return 0;
}
