// The speed target of issue 22: auditing one of the paper-jmap experiment's 150 s sequences
// that has ground truth takes at most 10 s on 2 cores. Simulates sequence S01 as
// docs/experiments/paper-jmap/run.sh does (the real JMap, its world.json, start 1.4,-7.0, seed
// 101, 12 random goals), writes it as a log, then times reading it and auditing the map
// against it (median of --repeat runs). Without ../shared/data/hsmcl-jmap, on maps/demo-office.
//
//   build/tests/benchmarks/audit_benchmark [--repeat 5]

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include "core/audit/audit.hpp"
#include "core/common/error.hpp"
#include "core/common/temp_dir.hpp"
#include "core/map/maphisto.hpp"
#include "core/map/native_format.hpp"
#include "core/sim/simulator.hpp"

namespace {

namespace fs = std::filesystem;
using namespace floorcue;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int run(int repeat) {
  const fs::path jmap = fs::path(FLOORCUE_SHARED_DATA_DIR) / "hsmcl-jmap";
  const bool real = fs::exists(jmap / "floor.config");
  sim::SimulationConfig sc;
  sc.duration_s = 150.0;
  SemanticMap map;
  if (real) {
    map = import_maphisto(jmap).map;
    sc.world =
        sim::load_world_config(fs::path(FLOORCUE_SOURCE_DIR) / "docs/experiments/paper-jmap/world.json");
    sc.start = Point2(1.4, -7.0);
    sc.seed = 101;
    sc.random_goals = 12;
  } else {
    map = load_semantic_map(fs::path(FLOORCUE_SOURCE_DIR) / "maps/demo-office/demo-office.floorcue.json");
  }
  const TempDir tmp("audit-benchmark");
  const fs::path log = tmp.path() / "S01.jsonl.gz";
  (void)sim::simulate_to_file(map, sc, log);
  std::vector<double> read_s, audit_s;
  AuditResult result;
  for (int i = 0; i < repeat; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<AuditLog> logs = {read_audit_log(log)};
    read_s.push_back(seconds_since(t0));
    const auto t1 = std::chrono::steady_clock::now();
    result = audit_map(map, 0, logs);
    audit_s.push_back(seconds_since(t1));
  }
  std::sort(read_s.begin(), read_s.end());
  std::sort(audit_s.begin(), audit_s.end());
  const auto mid = static_cast<size_t>(repeat / 2);
  std::printf("map:     %s (%zu objects), 150 s sequence, %d frames\n",
              real ? "JMap (paper-jmap S01)" : "demo office", map.levels[0].objects.size(),
              result.logs.empty() ? 0 : result.logs[0].frames);
  std::printf("read:    %.3f s (median of %d)\n", read_s[mid], repeat);
  std::printf("audit:   %.3f s (median of %d), %zu findings\n", audit_s[mid], repeat, result.findings.size());
  std::printf("total:   %.3f s; target <= 10 s on 2 cores\n", read_s[mid] + audit_s[mid]);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 5;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
  }
  try {
    return run(repeat);
  } catch (const floorcue::Error& e) {
    std::fprintf(stderr, "audit_benchmark: %s\n", e.what());
    return 2;
  }
}
