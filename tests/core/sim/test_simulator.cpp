#include "core/sim/simulator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/common/error.hpp"
#include "core/log/log_reader.hpp"
#include "core/map/native_format.hpp"
#include "core/sim/ray_cast.hpp"
#include "core/sim/route.hpp"
#include "tests/core/localization/synthetic_world.hpp"
#include "tests/core/sim/reference_ray_march.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue::sim {
namespace {

struct Recorded {
  LogHeader header;
  std::vector<LogRecord> records;
  SimulationSummary summary;
};

Recorded run(const SemanticMap& map, const SimulationConfig& config) {
  Recorded out;
  out.summary = simulate(
      map, config, [&](const LogHeader& h) { out.header = h; },
      [&](const LogRecord& r) { out.records.push_back(r); });
  return out;
}

// Perfect sensors in a world that is the map: what a test can check against geometry.
SimulationConfig perfect(double duration_s = 30.0) {
  SimulationConfig c;
  c.world = WorldConfig::exact();
  c.rig.odometry = OdometryNoise::exact();
  c.rig.lidar_noise = {0.0, 0.0, 0.0, 0.0};
  c.rig.detector.detection_probability = 1.0;
  c.rig.detector.false_positives_per_image = 0.0;
  c.rig.detector.confusion_probability = 0.0;
  c.rig.detector.bbox_sigma_px = 0.0;
  c.duration_s = duration_s;
  return c;
}

// The office without furniture the LiDAR would see: its world's LiDAR grid is the floor plan.
SemanticMap office_without_furniture() {
  SemanticMap map = test::make_office_map();
  std::erase_if(map.levels[0].objects, [](const Object& o) {
    return o.class_name != "door" && o.class_name != "whiteboard" && o.class_name != "extinguisher";
  });
  return map;
}

// The ground truth at `t`, linearly interpolated between the records around it (cameras
// run at 3.5 Hz, the ground truth at 20 Hz).
Pose2 truth_at(const std::vector<LogRecord>& records, double t) {
  std::optional<GroundTruthRecord> before;
  for (const LogRecord& r : records) {
    const auto* g = std::get_if<GroundTruthRecord>(&r);
    if (g == nullptr) continue;
    if (g->t_s == t) return g->pose;
    if (g->t_s < t) {
      before = *g;
      continue;
    }
    if (!before) break;
    const double a = (t - before->t_s) / (g->t_s - before->t_s);
    const Pose2& p = before->pose;
    return {p.x_m + a * (g->pose.x_m - p.x_m), p.y_m + a * (g->pose.y_m - p.y_m),
            wrap_angle(p.yaw_rad + a * wrap_angle(g->pose.yaw_rad - p.yaw_rad))};
  }
  ADD_FAILURE() << "no ground truth around t = " << t;
  return {};
}

TEST(Simulator, LidarAtTheTruePoseMatchesAFreshRayCast) {
  const SemanticMap map = office_without_furniture();
  const OccupancyGrid& g = map.levels[0].floor_plan.grid;
  const Recorded rec = run(map, perfect(20.0));
  int scans = 0;
  for (const LogRecord& r : rec.records) {
    const auto* scan = std::get_if<ScanRecord>(&r);
    if (scan == nullptr || ++scans % 10 != 1) continue;
    const LidarInfo& l = rec.header.lidars[static_cast<size_t>(scan->lidar)];
    const Pose2 sensor = compose(truth_at(rec.records, scan->t_s), l.pose);
    for (int b = 0; b < l.count; b += 13) {
      const double expected =
          test::march_ray(g, {sensor.x_m, sensor.y_m}, sensor.yaw_rad + l.beam_angle_rad(b), l.range_max_m);
      const double got = scan->ranges_m[static_cast<size_t>(b)];
      ASSERT_EQ(std::isnan(got), std::isnan(expected) || expected < l.range_min_m)
          << "t " << scan->t_s << " beam " << b;
      if (!std::isnan(got)) {
        EXPECT_NEAR(got, expected, 0.0016) << "t " << scan->t_s << " beam " << b;  // 1 mm rounding
      }
    }
  }
  EXPECT_GT(scans, 100);
}

// Every detection is of an object in the camera's field of view, within range and in line
// of sight; a route inside office A never sees the kitchen behind two walls.
TEST(Simulator, DetectsOnlyObjectsInViewAndLineOfSight) {
  const SemanticMap map = test::make_office_map();
  const Level& level = map.levels[0];
  SimulationConfig c = perfect(40.0);
  c.waypoints = {{1.0, 3.0}, {3.0, 3.5}, {3.0, 6.0}, {1.0, 5.0}};
  const Recorded rec = run(map, c);
  std::map<std::string, int> seen;
  for (const LogRecord& r : rec.records) {
    const auto* d = std::get_if<DetectionsRecord>(&r);
    if (d == nullptr) continue;
    const CameraInfo& cam = rec.header.cameras[static_cast<size_t>(d->camera)];
    const Pose2 cp = compose(truth_at(rec.records, d->t_s), cam.pose);
    for (const Detection& det : d->objects) {
      ++seen[det.class_name];
      // Some object of the class has its box's bearing range overlapping the detection's.
      const double b_left = cam.column_bearing_rad(det.bbox_px[0]);
      const double b_right = cam.column_bearing_rad(det.bbox_px[2]);
      bool explained = false;
      for (const Object& o : level.objects) {
        if (o.class_name != det.class_name) continue;
        const Rect rect = o.rect.normalized();
        // The object's angular extent from the camera (its corners' bearings, about its centre's).
        const Point2 eye(cp.x_m, cp.y_m);
        const Point2 dc = rect.center() - eye;
        const double centre = std::atan2(dc.y(), dc.x());
        double lo = 0.0, hi = 0.0;
        for (const Point2& corner :
             test::rect_polygon(rect.x_min_m, rect.y_min_m, rect.x_max_m, rect.y_max_m)) {
          const Point2 v = corner - eye;
          const double a = wrap_angle(std::atan2(v.y(), v.x()) - centre);
          lo = std::min(lo, a);
          hi = std::max(hi, a);
        }
        const double b = wrap_angle(centre - cp.yaw_rad);
        const double tolerance = 0.02;
        if (b + lo - tolerance <= b_right && b + hi + tolerance >= b_left &&
            dc.norm() <= c.rig.detector.max_range_m + 2.0) {
          explained = true;
        }
      }
      EXPECT_TRUE(explained) << det.class_name << " at t " << d->t_s << " camera " << cam.id;
    }
  }
  EXPECT_GT(seen["desk"], 0);
  EXPECT_GT(seen["whiteboard"], 0);
  EXPECT_EQ(seen["sink"], 0) << "the kitchen is two walls away";
  EXPECT_EQ(seen["oven"], 0);
  EXPECT_EQ(seen["storage"], 0) << "office B's storage is behind the wall";
}

TEST(Simulator, TheRouteKeepsClearOfWallsAtARealisticSpeed) {
  const SemanticMap map = test::make_office_map();
  SimulationConfig c;
  c.duration_s = 90.0;
  c.seed = 5;
  const Recorded rec = run(map, c);
  const RoutePlanner floor(map.levels[0].floor_plan.grid, c.rig.radius_m - 0.06);
  std::optional<GroundTruthRecord> last;
  double max_speed = 0.0;
  for (const LogRecord& r : rec.records) {
    const auto* g = std::get_if<GroundTruthRecord>(&r);
    if (g == nullptr) continue;
    EXPECT_TRUE(floor.drivable({g->pose.x_m, g->pose.y_m})) << "t " << g->t_s;
    if (last)
      max_speed = std::max(max_speed, std::hypot(g->pose.x_m - last->pose.x_m, g->pose.y_m - last->pose.y_m) /
                                          (g->t_s - last->t_s));
    last = *g;
  }
  EXPECT_LE(max_speed, c.rig.speed_mps * 1.01);
  EXPECT_GT(rec.summary.distance_m, 10.0);
  EXPECT_GE(rec.summary.rooms_visited.size(), 3U) << "through doors into other rooms";
}

TEST(Simulator, OdometryDriftsButWithoutNoiseFollowsTheTruth) {
  const SemanticMap map = test::make_office_map();
  auto final_gap = [&](const SimulationConfig& c) {
    const Recorded rec = run(map, c);
    std::optional<Pose2> odom0, gt0, odom1, gt1;
    for (const LogRecord& r : rec.records) {
      if (const auto* o = std::get_if<OdomRecord>(&r)) (odom0 ? odom1 : odom0) = o->pose;
      if (const auto* g = std::get_if<GroundTruthRecord>(&r)) (gt0 ? gt1 : gt0) = g->pose;
    }
    // Odometry's motion, placed at the true start, against the true end.
    const Pose2 predicted = compose(*gt0, between(*odom0, *odom1));
    return std::hypot(predicted.x_m - gt1->x_m, predicted.y_m - gt1->y_m);
  };
  SimulationConfig c = perfect(60.0);
  c.seed = 2;
  EXPECT_LT(final_gap(c), 1e-6);
  c.rig.odometry = OdometryNoise{};
  EXPECT_GT(final_gap(c), 0.05);
}

TEST(Simulator, OdometryErrsSlowlyAsRealWheelsDoNotAsTheFilterAssumes) {
  // Only the slow (Ornstein-Uhlenbeck) errors on: the heading error of consecutive metres is
  // strongly correlated, and a straight drive gets lateral slip and heading drift. The filter's
  // model (independent Gaussian noise per update) has neither correlation.
  const SemanticMap map = test::make_office_map();
  SimulationConfig c = perfect(60.0);
  c.seed = 4;
  c.rig.odometry = OdometryNoise::exact();
  c.rig.odometry.heading_ou_sigma_rad_per_m = 0.02;
  c.rig.odometry.heading_ou_length_m = 5.0;
  c.rig.odometry.slip_ou_sigma = 0.03;
  const Recorded rec = run(map, c);
  std::vector<Pose2> odom, truth;
  for (const LogRecord& r : rec.records) {
    if (const auto* o = std::get_if<OdomRecord>(&r)) odom.push_back(o->pose);
    if (const auto* g = std::get_if<GroundTruthRecord>(&r)) truth.push_back(g->pose);
  }
  ASSERT_EQ(odom.size(), truth.size());
  // Per-step rotation errors of steps that drove (not turned), in rad per metre.
  std::vector<double> drift;
  double lateral = 0.0;
  for (size_t i = 1; i < odom.size(); ++i) {
    const Pose2 u = between(odom[i - 1], odom[i]);
    const Pose2 g = between(truth[i - 1], truth[i]);
    const double d = std::hypot(g.x_m, g.y_m);
    if (d < 0.01 || std::abs(g.yaw_rad) > 0.01) continue;
    drift.push_back(wrap_angle(u.yaw_rad - g.yaw_rad) / d);
    lateral += std::abs(u.y_m - g.y_m);
  }
  ASSERT_GT(drift.size(), 100U);
  double mean = 0.0;
  for (double v : drift) mean += v;
  mean /= static_cast<double>(drift.size());
  double var = 0.0, cov = 0.0;
  for (size_t i = 0; i < drift.size(); ++i) {
    var += (drift[i] - mean) * (drift[i] - mean);
    if (i + 1 < drift.size()) cov += (drift[i] - mean) * (drift[i + 1] - mean);
  }
  EXPECT_GT(var, 0.0);
  EXPECT_GT(cov / var, 0.9);  // about exp(-0.02 m / 5 m) for 2 cm steps
  EXPECT_GT(lateral, 0.01);   // sideways error while driving straight
}

TEST(Simulator, LogPassesTheReadersChecksAndSameSeedSameLog) {
  const SemanticMap map = test::make_office_map();
  test::TempDir dir;
  SimulationConfig c;
  c.duration_s = 20.0;
  c.seed = 4;
  const SimulationSummary s = simulate_to_file(map, c, dir / "a.jsonl");
  (void)simulate_to_file(map, c, dir / "b.jsonl.gz");
  (void)simulate_to_file(map, c, dir / "c.jsonl");
  c.seed = 5;
  (void)simulate_to_file(map, c, dir / "d.jsonl");
  EXPECT_EQ(test::read_text(dir / "a.jsonl"), test::read_text(dir / "c.jsonl"));
  EXPECT_NE(test::read_text(dir / "a.jsonl"), test::read_text(dir / "d.jsonl"));
  // Read back strictly, the plain and the gzip log are the same records.
  LogReader plain(dir / "a.jsonl");
  LogReader gz(dir / "b.jsonl.gz");
  EXPECT_EQ(plain.header(), gz.header());
  size_t n = 0;
  std::map<size_t, size_t> kinds;
  while (auto r = plain.next()) {
    const auto r2 = gz.next();
    ASSERT_TRUE(r2.has_value());
    EXPECT_EQ(*r, *r2);
    ++kinds[r->index()];
    ++n;
  }
  EXPECT_FALSE(gz.next().has_value());
  EXPECT_EQ(n, s.records);
  EXPECT_EQ(kinds[0], 401U);       // odometry at 20 Hz for 20 s, both ends included
  EXPECT_EQ(kinds[1], 2U * 201U);  // two lidars at 10 Hz
  EXPECT_EQ(kinds[2], 4U * 71U);   // four cameras at 3.5 Hz
  EXPECT_EQ(kinds[3], 401U);
}

TEST(Simulator, PeopleShowUpInScansAndDetections) {
  const SemanticMap map = test::make_office_map();
  SimulationConfig without = perfect(30.0);
  SimulationConfig with = without;
  with.world.people = 6;
  const Recorded a = run(map, without);
  const Recorded b = run(map, with);
  size_t people = 0, differing = 0;
  for (size_t i = 0; i < b.records.size(); ++i) {
    if (const auto* d = std::get_if<DetectionsRecord>(&b.records[i])) {
      for (const Detection& det : d->objects) people += det.class_name == "person" ? 1 : 0;
    }
    const auto* sa = std::get_if<ScanRecord>(&a.records[i]);
    const auto* sb = std::get_if<ScanRecord>(&b.records[i]);
    if (sa != nullptr && sb != nullptr) {
      for (size_t k = 0; k < sa->ranges_m.size(); ++k) {
        if (!std::isnan(sb->ranges_m[k]) &&
            (std::isnan(sa->ranges_m[k]) || sb->ranges_m[k] < sa->ranges_m[k] - 0.05))
          ++differing;
      }
    }
  }
  EXPECT_GT(people, 0U);
  EXPECT_GT(differing, 100U) << "people stop LiDAR beams";
}

TEST(Simulator, UnreachableOrBlockedWaypointsAreClearErrors) {
  const SemanticMap map = test::make_office_map();
  SimulationConfig c = perfect(10.0);
  c.waypoints = {{1.0, 3.0}, {4.0, 5.0}};  // inside the A | B wall
  try {
    (void)run(map, c);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("waypoint 1"), std::string::npos) << e.what();
  }
}

TEST(Simulator, ATourVisitsEveryRoomOfTheFloorNearestFirst) {
  // The demo office: a corridor and eight offices off it, four to each side.
  const SemanticMap map =
      load_semantic_map(test::source_dir() / "maps/demo-office/demo-office.floorcue.json");
  const Level& level = map.levels[0];
  SimulationConfig c;
  c.world.closed_door_fraction = 0.0;
  c.tour = true;
  c.seed = 4;
  c.duration_s = 400.0;
  const Recorded rec = run(map, c);
  ASSERT_EQ(rec.summary.tour_rooms, level.rooms.size());
  EXPECT_EQ(rec.summary.rooms_visited.size(), level.rooms.size());
  // Most of the time a random route of as many goals spends going back and forth; the tour
  // takes each office once, so its time is near the sum of one visit per room.
  EXPECT_GT(rec.summary.tour_s, 30.0);
  EXPECT_LT(rec.summary.tour_s, c.duration_s);
  // The first visits follow the tour: every room is entered before tour_s (plus the time to
  // cross into it), and each room only once before the tour ends.
  std::vector<int> order;
  for (const LogRecord& r : rec.records) {
    const auto* g = std::get_if<GroundTruthRecord>(&r);
    if (g == nullptr || g->t_s > rec.summary.tour_s + 1.0) continue;
    for (int id : level.rooms_at({g->pose.x_m, g->pose.y_m})) {
      const Room* room = level.find_room(id);
      if (room->category == "corridor") continue;
      if (order.empty() || order.back() != id) order.push_back(id);
    }
  }
  std::sort(order.begin(), order.end());
  const size_t offices = static_cast<size_t>(std::count_if(
      level.rooms.begin(), level.rooms.end(), [](const Room& r) { return r.category != "corridor"; }));
  EXPECT_EQ(order.size(), offices) << "each office entered exactly once during the tour";
  EXPECT_TRUE(std::adjacent_find(order.begin(), order.end()) == order.end());

  // Shorter than the tour: cut short, with fewer rooms visited.
  c.duration_s = rec.summary.tour_s / 3;
  EXPECT_LT(run(map, c).summary.rooms_visited.size(), level.rooms.size());
}

TEST(Simulator, ATourFromBehindAClosedDoorIsTheStartRoomAlone) {
  SemanticMap map = load_semantic_map(test::source_dir() / "maps/demo-office/demo-office.floorcue.json");
  SimulationConfig c;
  c.world.closed_door_fraction = 1.0;
  c.tour = true;
  c.duration_s = 20.0;
  const Room& office = map.levels[0].rooms.back();
  const Rect box = bounding_box(office.region);
  c.start = box.center();
  const Recorded rec = run(map, c);
  EXPECT_EQ(rec.summary.tour_rooms, 1U);
  EXPECT_EQ(rec.summary.tour_s, 0.0);
  ASSERT_EQ(rec.summary.rooms_visited.size(), 1U);
  EXPECT_EQ(rec.summary.rooms_visited.front(), office.name);
}

TEST(Simulator, AStartWhereTheRobotDoesNotFitMovesToTheNearestPlaceThatFits) {
  const SemanticMap map = test::make_office_map();
  SimulationConfig c = perfect(5.0);
  c.start = Point2(4.0, 5.0);  // in the wall between offices A and B
  const Recorded rec = run(map, c);
  const Pose2 first = truth_at(rec.records, 0.0);
  EXPECT_LT(std::hypot(first.x_m - 4.0, first.y_m - 5.0), 0.5);
  EXPECT_GT(std::hypot(first.x_m - 4.0, first.y_m - 5.0), 0.3);  // the robot's radius from the wall
  c.start = Point2(30.0, 30.0);                                  // off the map
  try {
    (void)run(map, c);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("within 2 m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace floorcue::sim
