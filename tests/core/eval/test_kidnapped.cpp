// Issue 17: a filter that is hard to lose. The robot is carried away mid-log (its ground truth
// jumps to another room of the demo map while the odometry goes on smoothly): the filter must
// be back within 0.3 m within 30 s, and stay there.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/overloaded.hpp"
#include "core/eval/metrics.hpp"
#include "core/eval/runner.hpp"
#include "core/log/log_reader.hpp"
#include "core/log/log_writer.hpp"
#include "core/map/native_format.hpp"
#include "core/sim/simulator.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

std::vector<LogRecord> read_all(const std::filesystem::path& log, LogHeader* header = nullptr) {
  LogReader reader(log);
  if (header != nullptr) *header = reader.header();
  std::vector<LogRecord> out;
  while (std::optional<LogRecord> r = reader.next()) out.push_back(std::move(*r));
  return out;
}

// Log `a` until `kidnap_s`, then log `b` shifted to start there, its odometry continuing a's
// (the wheels never noticed) and its ground truth where the robot really is.
void splice(const std::filesystem::path& a, const std::filesystem::path& b, double kidnap_s,
            const std::filesystem::path& out) {
  LogHeader header;
  const std::vector<LogRecord> first = read_all(a, &header);
  const std::vector<LogRecord> second = read_all(b);
  LogWriter writer(out, header);
  Pose2 last_odom_a;
  for (const LogRecord& r : first) {
    if (record_time_s(r) >= kidnap_s) break;
    if (const auto* o = std::get_if<OdomRecord>(&r)) last_odom_a = o->pose;
    writer.write(r);
  }
  std::optional<Pose2> first_odom_b;
  for (LogRecord r : second) {
    std::visit(Overloaded{[&](OdomRecord& o) {
                            if (!first_odom_b) first_odom_b = o.pose;
                            o.pose = compose(last_odom_a, between(*first_odom_b, o.pose));
                            o.t_s += kidnap_s;
                          },
                          [&](auto& other) { other.t_s += kidnap_s; }},
               r);
    writer.write(r);
  }
  writer.close();
}

TEST(KidnappedRobot, IsFoundAgainWithin30Seconds) {
  const std::filesystem::path map_path = test::source_dir() / "maps/demo-office/demo-office.floorcue.json";
  const SemanticMap map = load_semantic_map(map_path);
  test::TempDir tmp;
  // One world (one seed), two routes: from Office 101, and from Office 106 across the building.
  auto simulate = [&](Point2 start, const std::string& name) {
    sim::SimulationConfig c;
    c.seed = 5;
    c.duration_s = 60.0;
    c.start = start;
    (void)sim::simulate_to_file(map, c, tmp / name);
    return tmp / name;
  };
  const double kidnap_s = 30.0;
  splice(simulate({2.2, 10.0}, "a.jsonl"), simulate({14.5, 2.5}, "b.jsonl"), kidnap_s,
         tmp / "kidnapped.jsonl");

  EvaluationOptions o;
  o.methods = {Method::kSmcl};
  o.runs = 1;
  o.localizer.particles = 5000;
  o.threads = 1;
  o.track_std = Pose2{0.2, 0.2, 0.1};
  o.runs_dir = tmp / "runs";
  o.visibility_file = tmp / "demo.visibility";
  const EvaluationResult r = run_evaluation(map, map_path, {tmp / "kidnapped.jsonl"}, o);
  const EvaluatedRun& run = r.results.front();
  const std::vector<PoseError> errors = pose_errors(run.estimate, r.logs.front().truth.ground_truth);
  double lost_before_s = 0.0;  // not converged before the kidnapping: tracking worked
  std::optional<double> back_s;
  for (size_t i = 0; i + 1 < errors.size(); ++i) {
    const double dt = errors[i + 1].t_s - errors[i].t_s;
    if (errors[i].t_s < kidnap_s && !errors[i].converged) lost_before_s += dt;
    if (errors[i].t_s > kidnap_s + 0.5 && !back_s && errors[i].translation_m <= 0.3)
      back_s = errors[i].t_s - kidnap_s;
  }
  EXPECT_LT(lost_before_s, 1.0);
  ASSERT_TRUE(back_s) << "never found again";
  EXPECT_LE(*back_s, 30.0);
  // ... and it stays: the last 5 s of the log are within 0.3 m.
  const double end_s = errors.back().t_s;
  for (const PoseError& e : errors) {
    if (e.t_s >= end_s - 5.0) {
      EXPECT_LE(e.translation_m, 0.3) << "at t = " << e.t_s;
    }
  }
}

}  // namespace
}  // namespace floorcue
