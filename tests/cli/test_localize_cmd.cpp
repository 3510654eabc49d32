// floorcue localize and floorcue train-rooms, end to end.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "core/common/json_text.hpp"
#include "core/common/schema.hpp"
#include "core/localization/room_classifier.hpp"
#include "core/log/log_writer.hpp"
#include "core/log/tum_trajectory.hpp"
#include "core/map/map_server.hpp"
#include "core/map/native_format.hpp"
#include "tests/core/localization/synthetic_world.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

namespace fs = std::filesystem;
using test::run_floorcue;
using test::TempDir;

using test::shell_quote;
fs::path youbot() { return test::shared_data_dir() / "hsmcl-youbot"; }
const Pose2 kYouBotTruth{-0.1538, 0.3127, -3.0874};  // first ground-truth record of the log

// Weighted standard deviations of x and y of a particle snapshot, [[x, y, yaw, w], ...].
std::pair<double, double> xy_spread(const nlohmann::ordered_json& particles) {
  double sw = 0, mx = 0, my = 0;
  for (const auto& p : particles) {
    const double w = p[3].get<double>();
    sw += w;
    mx += w * p[0].get<double>();
    my += w * p[1].get<double>();
  }
  mx /= sw;
  my /= sw;
  double vx = 0, vy = 0;
  for (const auto& p : particles) {
    const double w = p[3].get<double>() / sw;
    vx += w * (p[0].get<double>() - mx) * (p[0].get<double>() - mx);
    vy += w * (p[1].get<double>() - my) * (p[1].get<double>() - my);
  }
  return {std::sqrt(vx), std::sqrt(vy)};
}

TEST(LocalizeCmd, TracksTheRealYouBotFromAnOffsetPrior) {
  // The robot stands still: only the LiDAR can pull a prior 0.3 m and 0.15 rad off the truth
  // (std 0.3) onto it. Without Table II's gate every one of the 11 frames weighs.
  FLOORCUE_REQUIRE_SHARED_DATA("hsmcl-youbot");
  TempDir tmp;
  test::write_text(tmp / "localizer.json", R"({"update": {"min_distance_m": 0}})");
  const auto r = run_floorcue("localize " + shell_quote(youbot() / "YouBotMap.yaml") + " " +
                              shell_quote(youbot() / "youbot-11-frames.jsonl") +
                              " --method mcl --particles 2000 --seed 1 --initial-pose 0.1462,0.3127,3.0458"
                              " --initial-std 0.3,0.3,0.3 --config " +
                              shell_quote(tmp / "localizer.json") + " --particles-out " +
                              shell_quote(tmp / "p.jsonl") + " --every 0 -o " + shell_quote(tmp / "est.tum"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("real time"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("final estimate:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("initialisation:  tracking"), std::string::npos) << r.out;
  const auto est = read_tum(tmp / "est.tum");
  ASSERT_EQ(est.size(), 11U);
  const Pose2& p = est.back().pose;
  EXPECT_LT(std::hypot(p.x_m - kYouBotTruth.x_m, p.y_m - kYouBotTruth.y_m), 0.1);
  EXPECT_LT(std::abs(wrap_angle(p.yaw_rad - kYouBotTruth.yaw_rad)), 0.1);
  // The last particle snapshot is narrower than the prior in x and in y.
  std::istringstream lines(test::read_text(tmp / "p.jsonl"));
  std::string line, last;
  while (std::getline(lines, line)) last = line;
  const auto [sx, sy] = xy_spread(parse_json(last, "p.jsonl").at("particles"));
  EXPECT_LT(sx, 0.3);
  EXPECT_LT(sy, 0.3);
}

TEST(LocalizeCmd, OutputIsByteIdenticalOnAnyThreadCount) {
  FLOORCUE_REQUIRE_SHARED_DATA("hsmcl-youbot");
  TempDir tmp;
  std::string out[2];
  for (int threads = 1; threads <= 2; ++threads) {
    const fs::path est = tmp / ("est" + std::to_string(threads) + ".tum");
    const fs::path particles = tmp / ("p" + std::to_string(threads) + ".jsonl");
    const auto r =
        run_floorcue("localize " + shell_quote(youbot() / "YouBotMap.yaml") + " " +
                     shell_quote(youbot() / "youbot-11-frames.jsonl") +
                     " --method mcl --particles 3000 --seed 7" + " --threads " + std::to_string(threads) +
                     " -o " + shell_quote(est) + " --particles-out " + shell_quote(particles) + " --every 0");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    out[threads - 1] = test::read_text(est) + test::read_text(particles);
    // Each particle line is valid against its schema.
    std::istringstream lines(test::read_text(particles));
    std::string line;
    ASSERT_TRUE(std::getline(lines, line));
    EXPECT_TRUE(schema_violations(parse_json(line, "p"), "log-particles.schema.json").empty());
  }
  EXPECT_FALSE(out[0].empty());
  EXPECT_EQ(out[0], out[1]);
}

TEST(LocalizeCmd, BadInputIsAOneLineErrorWithExitTwo) {
  FLOORCUE_REQUIRE_SHARED_DATA("hsmcl-youbot");
  TempDir tmp;
  const std::string map = shell_quote(youbot() / "YouBotMap.yaml");
  auto r = run_floorcue("localize " + map + " " + shell_quote(tmp / "missing.jsonl") + " -o " +
                        shell_quote(tmp / "e.tum"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.jsonl"), std::string::npos) << r.err;
  r = run_floorcue("localize " + map + " " + shell_quote(youbot() / "youbot-11-frames.jsonl") +
                   " --initial-pose 1,2 -o " + shell_quote(tmp / "e.tum"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--initial-pose expects three numbers"), std::string::npos) << r.err;
  r = run_floorcue("localize " + map + " " + shell_quote(youbot() / "youbot-11-frames.jsonl") +
                   " --method hmcl -o " + shell_quote(tmp / "e.tum"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("method hmcl needs a room classifier"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--rooms rooms.knn.json); without one, use mcl"), std::string::npos) << r.err;
  test::write_text(tmp / "bad.jsonl",
                   "{\"type\":\"header\",\"format\":\"floorcue-log\",\"version\":1}\n{\"type\":\"odom\"}\n");
  r = run_floorcue("localize " + map + " " + shell_quote(tmp / "bad.jsonl") + " --method mcl -o " +
                   shell_quote(tmp / "e.tum"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.jsonl:2"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "e.tum"));  // nothing half-written
}

// The synthetic office saved as a native map, and a log of a robot touring it.
void write_office(const fs::path& dir) {
  SemanticMap map = test::make_office_map(0.1);
  map.levels[0].floor_plan.image = "office.png";
  save_occupancy_image(map.levels[0].floor_plan.grid, dir / "office.png");
  save_semantic_map(map, dir / "office.floorcue.json");
  const auto traj = test::route_trajectory(
      {{1, 1}, {2, 1}, {2, 5}, {2, 1}, {10, 1}, {10, 5}, {10, 1}, {6, 1}, {6, 5}}, 0.0, 0.5, 1.0, 20.0);
  LogWriter w(dir / "tour.jsonl.gz", test::youbot_rig(91));
  test::simulate_log(map, w.header(), traj, {}, [&](const LogRecord& r) { w.write(r); });
  w.close();
}

TEST(TrainRoomsCmd, TrainsFromGroundTruthAndHmclStartsInTheRightCategory) {
  TempDir tmp;
  write_office(tmp.path());
  auto r =
      run_floorcue("train-rooms " + shell_quote(tmp / "office.floorcue.json") + " " +
                   shell_quote(tmp / "tour.jsonl.gz") + " -k 3 -o " + shell_quote(tmp / "rooms.knn.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const RoomClassifier c = load_room_classifier(tmp / "rooms.knn.json");
  EXPECT_EQ(c.k, 3);
  EXPECT_GT(c.samples.size(), 20U);
  EXPECT_NE(r.out.find("kitchen"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("office"), std::string::npos) << r.out;
  // hmcl on a log that starts in the kitchen, looking at the sink.
  {
    SemanticMap map = load_semantic_map(tmp / "office.floorcue.json");
    LogWriter w(tmp / "kitchen.jsonl", test::youbot_rig(91));
    test::simulate_log(map, w.header(),
                       test::route_trajectory({{10.5, 6.0}, {10.5, 6.5}}, 1.57, 0.2, 1.0, 20.0), {},
                       [&](const LogRecord& rec) { w.write(rec); });
    w.close();
  }
  r = run_floorcue("localize " + shell_quote(tmp / "office.floorcue.json") + " " +
                   shell_quote(tmp / "kitchen.jsonl") + " --method hmcl --particles 500 --rooms " +
                   shell_quote(tmp / "rooms.knn.json") + " -o " + shell_quote(tmp / "e.tum"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("rooms of category \"kitchen\""), std::string::npos) << r.out;
}

// Issue 27: the same seed gives the same trajectory bytes on every SIMD path of the beam-end
// kernel (FLOORCUE_SIMD) and on any thread count.
TEST(LocalizeCmd, TheTrajectoryIsTheSameOnEverySimdPathAndThreadCount) {
  TempDir tmp;
  const fs::path map = test::source_dir() / "maps/demo-office/demo-office.floorcue.json";
  ASSERT_EQ(run_floorcue("simulate " + shell_quote(map) + " --seed 4 --duration 20 -q -o " +
                         shell_quote(tmp / "run.jsonl.gz"))
                .exit_code,
            0);
  auto localize = [&](const std::string& simd, int threads) {
    const fs::path tum = tmp / ("est-" + simd + "-" + std::to_string(threads) + ".tum");
    const std::string cmd = "FLOORCUE_SIMD=" + simd + " " + shell_quote(test::cli_binary()) + " localize " +
                            shell_quote(map) + " " + shell_quote(tmp / "run.jsonl.gz") +
                            " --method smcl --particles 3000 --seed 2 --threads " + std::to_string(threads) +
                            " -q -o " + shell_quote(tum) + " >/dev/null 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    return test::read_text(tum);
  };
  const std::string reference = localize("scalar", 1);
  ASSERT_GT(reference.size(), 1000U);
  for (const char* simd : {"scalar", "avx2", "avx512"}) {
    for (int threads : {1, 2}) {
      EXPECT_EQ(localize(simd, threads), reference) << simd << ", " << threads << " thread(s)";
    }
  }
}

}  // namespace
}  // namespace floorcue
