// Issue 6's end-to-end check: hsmcl localizes globally on logs simulated in the demo map,
// whose eight rooms are congruent (only the objects tell them apart).
#include <gtest/gtest.h>

#include <cmath>

#include "core/eval/runner.hpp"
#include "core/localization/room_training.hpp"
#include "core/map/native_format.hpp"
#include "core/sim/simulator.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

TEST(GlobalLocalization, HsmclConvergesOnSimulatedLogsOfTheDemoMap) {
  const std::filesystem::path map_path = test::source_dir() / "maps/demo-office/demo-office.floorcue.json";
  const SemanticMap map = load_semantic_map(map_path);
  test::TempDir tmp;
  auto simulate = [&](uint64_t seed, const std::string& name) {
    sim::SimulationConfig c;  // the default world: objects off as in real maps, people, clutter
    c.seed = seed;
    c.duration_s = 60.0;
    const std::filesystem::path log = tmp / (name + ".jsonl.gz");
    (void)sim::simulate_to_file(map, c, log);
    return log;
  };
  // The room classifier learns from separate runs, as the paper's from its training recordings.
  std::vector<std::filesystem::path> training;
  for (uint64_t seed : {31, 32, 33}) training.push_back(simulate(seed, "train-" + std::to_string(seed)));
  save_room_classifier(train_room_classifier(map, 0, training, {}), tmp / "rooms.knn.json");
  std::vector<std::filesystem::path> logs;
  for (uint64_t seed : {21, 22, 23}) logs.push_back(simulate(seed, "demo-" + std::to_string(seed)));

  EvaluationOptions o;
  o.methods = {Method::kHsmcl};
  o.runs = 1;
  o.localizer.particles = 10000;
  o.threads = 2;
  o.rooms = tmp / "rooms.knn.json";
  o.runs_dir = tmp / "runs";
  o.visibility_file = tmp / "demo.visibility";  // not beside the map in the source tree
  const EvaluationResult r = run_evaluation(map, map_path, logs, o);
  ASSERT_EQ(r.results.size(), 3U);
  // A filter can settle in a congruent neighbour room (seed 23 does, 4 m off, with smcl too),
  // so the claim is about most runs: they converge within 30 s and, at the end of the log, are
  // still where the robot is.
  int localized = 0;
  for (const EvaluatedRun& run : r.results) {
    if (!run.metrics.convergence_s || *run.metrics.convergence_s >= 30.0 || run.estimate.empty()) {
      continue;
    }
    const Pose2 last = run.estimate.back().pose;
    const Pose2 truth = r.logs[run.log].truth.ground_truth.back().pose;
    const bool at_truth = std::hypot(last.x_m - truth.x_m, last.y_m - truth.y_m) < 0.3 &&
                          std::abs(wrap_angle(last.yaw_rad - truth.yaw_rad)) < 0.3;
    localized += at_truth ? 1 : 0;
  }
  EXPECT_GE(localized, 2);
}

}  // namespace
}  // namespace floorcue
