#include "core/sim/simulator.hpp"
#include "core/sim/text_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "core/common/error.hpp"
#include "core/common/json_text.hpp"
#include "core/common/schema.hpp"
#include "core/log/log_writer.hpp"
#include "core/sim/ray_cast.hpp"
#include "core/sim/route.hpp"

namespace floorcue::sim {

namespace {

// Independent random streams (Rng::for_stream), so that e.g. a change of the detector
// model does not change the route.
enum Stream : uint64_t {
  kWorldStream = 1,
  kRouteStream,
  kOdomStream,
  kPeopleStream,
  kLidarStream,
  kCameraStream,
  kTextStream,  // last: a stream of its own, so logs of maps without signs stay as they were
};

constexpr double kTrajectoryDt = 0.01;  // the true motion is sampled at 100 Hz
constexpr double kPeopleDt = 0.1;

// An Ornstein-Uhlenbeck process over a path length s (distance driven, or angle turned):
// stationary std `sigma`, correlation length `length`; exact discretisation, so the process is
// the same whatever the odometry rate. Starts from its stationary distribution.
class OuProcess {
 public:
  OuProcess(double sigma, double length, Rng& rng)
      : sigma_(sigma), length_(length), value_(sigma > 0.0 ? rng.normal(0.0, sigma) : 0.0) {}
  double advance(double ds, Rng& rng) {
    if (!(sigma_ > 0.0) || !(length_ > 0.0) || ds <= 0.0) return value_;
    const double decay = std::exp(-ds / length_);
    value_ = value_ * decay + sigma_ * std::sqrt(1.0 - decay * decay) * rng.normal();
    return value_;
  }

 private:
  double sigma_;
  double length_;
  double value_;
};

double stamp_time(uint64_t k, double hz) { return std::round(static_cast<double>(k) * 1e6 / hz) / 1e6; }

// Rounds to a multiple of `step` (0.1, 0.001, ...) so that the log prints short decimals.
double round_to_step(double v, double step) {
  if (!(step > 0.0)) return v;
  const double per_unit = std::round(1.0 / step);
  return std::round(v * per_unit) / per_unit;
}

// Poses sampled every `dt` from t = 0, linearly interpolated (yaw on the short arc).
class Timeline {
 public:
  Timeline(std::vector<Pose2> poses, double dt) : poses_(std::move(poses)), dt_(dt) {}
  [[nodiscard]] double end_s() const {
    return poses_.empty() ? 0.0 : static_cast<double>(poses_.size() - 1) * dt_;
  }
  [[nodiscard]] Pose2 at(double t_s) const {
    if (poses_.empty()) return {};
    const double f = std::clamp(t_s / dt_, 0.0, static_cast<double>(poses_.size() - 1));
    const auto i = static_cast<size_t>(std::floor(f));
    if (i + 1 >= poses_.size()) return poses_.back();
    const double a = f - static_cast<double>(i);
    const Pose2& p = poses_[i];
    const Pose2& q = poses_[i + 1];
    return {p.x_m + a * (q.x_m - p.x_m), p.y_m + a * (q.y_m - p.y_m),
            wrap_angle(p.yaw_rad + a * wrap_angle(q.yaw_rad - p.yaw_rad))};
  }

 private:
  std::vector<Pose2> poses_;
  double dt_;
};

// Appends the path from `from` through random goals until `min_length_m` of path or
// `goals` goals, whichever is later.
void extend_random(const RoutePlanner& planner, const Level& level, Rng& rng, std::vector<Point2>& path,
                   int goals, double min_length_m) {
  double length = 0.0;
  for (size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  int reached = 0;
  int failures = 0;
  while ((reached < goals || length < min_length_m) && failures < 50) {
    const Point2 from = path.back();
    const std::vector<int> here = level.rooms_at(from);
    const std::optional<int> avoid = here.empty() ? std::nullopt : std::optional<int>(here.front());
    const std::optional<Point2> goal = planner.random_point(rng, level, from, avoid);
    std::optional<std::vector<Point2>> leg;
    if (goal && (*goal - from).norm() > 1.0) leg = planner.plan(from, *goal);
    if (!leg || leg->size() < 2) {
      ++failures;
      continue;
    }
    for (size_t i = 1; i < leg->size(); ++i) {
      length += ((*leg)[i] - path.back()).norm();
      path.push_back((*leg)[i]);
    }
    ++reached;
  }
}

// Appends a tour from the end of `path`: each room with a drivable cell connected to it, the
// nearest unvisited one next (of the three nearest in a straight line, the shortest drive).
// Returns how many rooms it visits, the one it starts in included.
size_t extend_tour(const RoutePlanner& planner, const Level& level, std::vector<Point2>& path) {
  std::vector<std::pair<int, Point2>> todo;  // room id, where to visit it
  for (const Room& room : level.rooms) {
    if (const std::optional<Point2> p = planner.room_point(room, path.back())) todo.emplace_back(room.id, *p);
  }
  const std::vector<int> start_rooms = level.rooms_at(path.back());
  std::erase_if(todo, [&](const auto& r) {
    return std::find(start_rooms.begin(), start_rooms.end(), r.first) != start_rooms.end();
  });
  size_t visited = start_rooms.empty() ? 0 : 1;
  while (!todo.empty()) {
    const Point2 from = path.back();
    std::sort(todo.begin(), todo.end(), [&](const auto& a, const auto& b) {
      return std::make_pair((a.second - from).norm(), a.first) <
             std::make_pair((b.second - from).norm(), b.first);
    });
    std::optional<std::vector<Point2>> best;
    size_t best_i = 0;
    double best_length = 0.0;
    for (size_t i = 0; i < std::min<size_t>(3, todo.size()); ++i) {
      std::optional<std::vector<Point2>> leg = planner.plan(from, todo[i].second);
      if (!leg) continue;
      double length = 0.0;
      for (size_t k = 1; k < leg->size(); ++k) length += ((*leg)[k] - (*leg)[k - 1]).norm();
      if (!best || length < best_length) {
        best = std::move(leg);
        best_i = i;
        best_length = length;
      }
    }
    if (!best) {  // the three nearest cannot be reached after all: drop them
      todo.erase(todo.begin(), todo.begin() + static_cast<std::ptrdiff_t>(std::min<size_t>(3, todo.size())));
      continue;
    }
    path.insert(path.end(), best->begin() + 1, best->end());
    todo.erase(todo.begin() + static_cast<std::ptrdiff_t>(best_i));
    ++visited;
  }
  return visited;
}

struct Person {
  Timeline track;
};


// The detections of one image (Sec. III-D: one YOLO pass per camera).
class DetectorSim {
 public:
  DetectorSim(const SemanticMap& map, const World& world, const DetectorModel& model, double person_radius_m)
      : world_(world), model_(model), person_radius_m_(person_radius_m) {
    for (const ObjectClass& c : map.classes) {
      if (!c.dynamic) static_classes_.push_back(c.name);
      if (c.name == "person" || c.name == "people") person_class_ = c.name;
    }
  }

  std::vector<Detection> detect(const CameraView& cam, const Pose2& camera_pose,
                                const std::vector<Point2>& people, Rng& rng) const {
    std::vector<Detection> out;
    const Point2 eye(camera_pose.x_m, camera_pose.y_m);
    for (const WorldObject& o : world_.objects)
      look_at(cam, camera_pose, eye, o.class_name, o.rect, o.profile, rng, out);
    if (!person_class_.empty()) {
      for (const Point2& p : people) {
        const double r = person_radius_m_;
        look_at(cam, camera_pose, eye, person_class_, {p.x() - r, p.y() - r, p.x() + r, p.y() + r},
                LidarProfile::kSolid, rng, out);
      }
    }
    // False positives: Poisson count (Knuth's method), random class and box.
    if (!static_classes_.empty() && model_.false_positives_per_image > 0.0) {
      const double limit = std::exp(-model_.false_positives_per_image);
      double prod = rng.uniform();
      while (prod > limit) {
        const CameraInfo& c = *cam.info;
        const double centre = rng.uniform(0.0, c.width_px);
        const double half = rng.uniform(10.0, 75.0);
        out.push_back({static_classes_[rng.below(static_classes_.size())],
                       confidence(rng, model_.false_positive_confidence_mean),
                       {round_to_step(std::max(0.0, centre - half), 0.1), round_to_step(c.cy_px - 60.0, 0.1),
                        round_to_step(std::min<double>(c.width_px, centre + half), 0.1),
                        round_to_step(c.cy_px + 60.0, 0.1)}});
        prod *= rng.uniform();
      }
    }
    return out;
  }

 private:
  double confidence(Rng& rng, double mean) const {
    return round_to_step(std::clamp(rng.normal(mean, model_.confidence_sigma), 0.05, 1.0), 0.001);
  }

  void look_at(const CameraView& cam, const Pose2& cp, const Point2& eye, const std::string& class_name,
               const Rect& r, LidarProfile profile, Rng& rng, std::vector<Detection>& out) const {
    const Point2 c = r.center();
    if ((c - eye).norm() > model_.max_range_m + std::max(r.width_m(), r.height_m())) return;
    // Nine sample points: corners, side midpoints, centre.
    const double xs[3] = {r.x_min_m, c.x(), r.x_max_m};
    const double ys[3] = {r.y_min_m, c.y(), r.y_max_m};
    // Points inside a wall (wall-mounted objects, door frames) count as seen when the ray
    // reaches the wall surface near them.
    const double tolerance = profile == LidarProfile::kFlush || profile == LidarProfile::kDoor ? 0.15 : 0.05;
    int visible = 0;
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, nearest = lo;
    for (double x : xs) {
      for (double y : ys) {
        const Point2 d = Point2(x, y) - eye;
        const double dist = d.norm();
        if (dist > model_.max_range_m || dist < 0.05) continue;
        const double world_angle = std::atan2(d.y(), d.x());
        const double b = wrap_angle(world_angle - cp.yaw_rad);
        if (b > cam.left_rad || b < cam.right_rad) continue;
        const double hit = cast_ray(world_.sight_grid, eye, world_angle, dist);
        if (!std::isnan(hit) && hit < dist - tolerance) continue;
        ++visible;
        lo = std::min(lo, b);
        hi = std::max(hi, b);
        nearest = std::min(nearest, dist);
      }
    }
    if (visible == 0 || visible < model_.min_visible_fraction * 9.0) return;
    const double p = model_.detection_probability * (1.0 - 0.5 * nearest / model_.max_range_m);
    if (rng.uniform() >= p) return;
    const CameraInfo& ci = *cam.info;
    const auto [u_min, u_max] = noisy_columns(ci, lo, hi, model_.bbox_sigma_px, rng);
    const double v_min = std::clamp(ci.cy_px - ci.fy_px * 0.6 / nearest, 0.0, ci.cy_px);
    const double v_max =
        std::clamp(ci.cy_px + ci.fy_px * 0.4 / nearest, ci.cy_px, static_cast<double>(ci.height_px));
    std::string reported = class_name;
    if (static_classes_.size() > 1 && rng.uniform() < model_.confusion_probability) {
      std::string other = reported;
      while (other == reported) other = static_classes_[rng.below(static_classes_.size())];
      reported = other;
    }
    out.push_back({reported,
                   confidence(rng, model_.confidence_mean),
                   {round_to_step(u_min, 0.1), round_to_step(v_min, 0.1), round_to_step(u_max, 0.1),
                    round_to_step(v_max, 0.1)}});
  }

  const World& world_;
  DetectorModel model_;
  double person_radius_m_;
  std::vector<std::string> static_classes_;
  std::string person_class_;
};

}  // namespace

SimulationSummary simulate(const SemanticMap& world_map, const SimulationConfig& config,
                           const std::function<void(const LogHeader&)>& on_header,
                           const std::function<void(const LogRecord&)>& emit,
                           const std::function<void(double fraction)>& on_progress) {
  const SensorRig& rig = config.rig;
  if (config.level >= world_map.levels.size())
    throw Error("the map has no level " + std::to_string(config.level));
  if (rig.lidars.empty()) throw Error("the sensor rig has no lidar");
  if (!(config.duration_s > 0.0)) throw Error("the duration must be a positive number of seconds");
  const Level& level = world_map.levels[config.level];
  Rng world_rng = Rng::for_stream(config.seed, kWorldStream);
  const World world = make_world(world_map, config.level, config.world, world_rng);
  const RoutePlanner planner(world.drive_grid, rig.radius_m);

  // The route.
  Rng route_rng = Rng::for_stream(config.seed, kRouteStream);
  std::vector<Point2> path;
  double start_yaw = config.start_yaw_rad;
  size_t tour_rooms = 0;
  double tour_s = 0.0;
  if (!config.waypoints.empty()) {
    for (size_t i = 0; i < config.waypoints.size(); ++i) {
      if (!planner.drivable(config.waypoints[i])) {
        throw Error("waypoint " + std::to_string(i) + " (" + std::to_string(config.waypoints[i].x()) + ", " +
                    std::to_string(config.waypoints[i].y()) + ") is not where the robot fits (closer than " +
                    std::to_string(rig.radius_m) + " m to an obstacle, or outside the free space)");
      }
    }
    path.push_back(config.waypoints.front());
    for (size_t i = 1; i < config.waypoints.size(); ++i) {
      const auto leg = planner.plan(path.back(), config.waypoints[i]);
      if (!leg)
        throw Error("waypoint " + std::to_string(i) + " cannot be reached from waypoint " +
                    std::to_string(i - 1));
      path.insert(path.end(), leg->begin() + 1, leg->end());
    }
  } else {
    // A given start moves to the nearest place where the robot fits in this world (furniture
    // and clutter differ from the map), up to 2 m away.
    const std::optional<Point2> start =
        config.start ? planner.nearest_drivable(*config.start, 2.0)
                     : planner.random_point(route_rng, level, std::nullopt, std::nullopt);
    if (!start) {
      throw Error(config.start ? "no place within 2 m of the start (" + std::to_string(config.start->x()) +
                                     ", " + std::to_string(config.start->y()) +
                                     ") where the robot fits (radius " + std::to_string(rig.radius_m) + " m)"
                               : "the map has no free space where the robot fits (radius " +
                                     std::to_string(rig.radius_m) + " m)");
    }
    path.push_back(*start);
    start_yaw = route_rng.uniform(-std::numbers::pi, std::numbers::pi);
    const double fill_m = config.duration_s * rig.speed_mps * 1.2;
    if (config.tour) {
      tour_rooms = extend_tour(planner, level, path);
      tour_s =
          kTrajectoryDt *
          static_cast<double>(
              follow_path(path, start_yaw, rig.speed_mps, rig.turn_rate_rad_s, kTrajectoryDt).size() - 1);
      extend_random(planner, level, route_rng, path, 0, fill_m);
    } else {
      extend_random(planner, level, route_rng, path, config.random_goals, fill_m);
    }
  }
  const Timeline truth(follow_path(path, start_yaw, rig.speed_mps, rig.turn_rate_rad_s, kTrajectoryDt),
                       kTrajectoryDt);
  const double end_s = std::min(config.duration_s, truth.end_s());

  // People walking around.
  std::vector<Person> people;
  if (config.world.people > 0) {
    Rng people_rng = Rng::for_stream(config.seed, kPeopleStream);
    const RoutePlanner walkers(world.drive_grid, config.world.person_radius_m);
    for (int i = 0; i < config.world.people; ++i) {
      const std::optional<Point2> start = walkers.random_point(people_rng, level, std::nullopt, std::nullopt);
      if (!start) break;
      std::vector<Point2> walk = {*start};
      extend_random(walkers, level, people_rng, walk, 1, end_s * config.world.person_speed_mps * 1.2 + 1.0);
      people.push_back({Timeline(
          follow_path(walk, 0.0, std::max(0.05, config.world.person_speed_mps), 2.0, kPeopleDt), kPeopleDt)});
    }
  }
  auto people_at = [&](double t_s) {
    std::vector<Point2> out;
    for (const Person& p : people) {
      const Pose2 q = p.track.at(t_s);
      out.emplace_back(q.x_m, q.y_m);
    }
    return out;
  };

  std::ostringstream notes;
  notes << "floorcue simulate: world from map \"" << world_map.name << "\" level " << level.id << ", seed "
        << config.seed << ", " << world.objects.size() << " objects, " << world.closed_doors.size()
        << " closed doors, " << world.clutter_boxes << " clutter boxes, " << people.size() << " people";
  const LogHeader header = rig.log_header(notes.str());
  on_header(header);

  std::vector<CameraView> cameras;
  for (const CameraInfo& c : rig.cameras) {
    cameras.push_back({&c, std::atan2(c.cx_px, c.fx_px), std::atan2(c.cx_px - c.width_px, c.fx_px)});
  }
  const DetectorSim detector(world_map, world, rig.detector, config.world.person_radius_m);
  const TextReaderSim text_reader(world_map.levels[config.level], world.sight_grid, rig.text_reader);

  SimulationSummary summary;
  summary.tour_rooms = tour_rooms;
  summary.tour_s = tour_s;
  summary.closed_doors = world.closed_doors.size();
  summary.world_objects = world.objects.size();
  summary.clutter_boxes = world.clutter_boxes;
  Rng odom_rng = Rng::for_stream(config.seed, kOdomStream);
  const double scale_bias = odom_rng.normal(0.0, rig.odometry.scale_bias_sigma);
  const double yaw_drift = odom_rng.normal(0.0, rig.odometry.yaw_drift_rad_per_m);
  const OdometryNoise& on = rig.odometry;
  OuProcess scale_ou(on.scale_ou_sigma, on.scale_ou_length_m, odom_rng);
  OuProcess slip_ou(on.slip_ou_sigma, on.slip_ou_length_m, odom_rng);
  OuProcess heading_ou(on.heading_ou_sigma_rad_per_m, on.heading_ou_length_m, odom_rng);
  OuProcess rotation_ou(on.rotation_ou_sigma, on.rotation_ou_length_rad, odom_rng);
  Pose2 odom;
  Pose2 last_truth = truth.at(0.0);
  uint64_t k_odom = 0, k_scan = 0, k_cam = 0;
  const double lidar_hz = rig.lidar_hz, camera_hz = rig.camera_hz, odom_hz = rig.odometry_hz;
  auto emit_counted = [&](const LogRecord& r) {
    emit(r);
    ++summary.records;
  };
  for (;;) {
    const double t_odom = stamp_time(k_odom, odom_hz);
    const double t_scan = stamp_time(k_scan, lidar_hz);
    const double t_cam =
        rig.cameras.empty() ? std::numeric_limits<double>::infinity() : stamp_time(k_cam, camera_hz);
    const double t = std::min({t_odom, t_scan, t_cam});
    if (t > end_s + 1e-9) break;
    const Pose2 pose = truth.at(t);
    if (t == t_odom) {
      const Pose2 inc = between(last_truth, pose);
      const double dist = std::hypot(inc.x_m, inc.y_m);
      const double turn = std::abs(inc.yaw_rad);
      // One draw a statement, so that the order is not the compiler's (world.cpp, shifted).
      const double scale_drift = scale_ou.advance(dist, odom_rng);
      const double gain =
          1.0 + scale_bias + scale_drift + odom_rng.normal(0.0, rig.odometry.translation_noise);
      // Slip is sideways to the direction of travel, in the robot frame.
      const double slip = slip_ou.advance(dist, odom_rng) * dist;
      const double dir = dist > 0.0 ? std::atan2(inc.y_m, inc.x_m) : 0.0;
      const double rotation_drift = rotation_ou.advance(turn, odom_rng);
      const double rot_gain = 1.0 + rotation_drift + odom_rng.normal(0.0, rig.odometry.rotation_noise);
      const Pose2 noisy{inc.x_m * gain - slip * std::sin(dir), inc.y_m * gain + slip * std::cos(dir),
                        inc.yaw_rad * rot_gain + (yaw_drift + heading_ou.advance(dist, odom_rng)) * dist};
      odom = compose(odom, noisy);
      summary.distance_m += dist;
      last_truth = pose;
      emit_counted(OdomRecord{t, odom});
      emit_counted(GroundTruthRecord{t, pose});
      for (int room_id : level.rooms_at({pose.x_m, pose.y_m})) {
        const Room* room = level.find_room(room_id);
        const std::string name = room == nullptr      ? ""
                                 : room->name.empty() ? "room " + std::to_string(room_id)
                                                      : room->name;
        if (!name.empty() && std::find(summary.rooms_visited.begin(), summary.rooms_visited.end(), name) ==
                                 summary.rooms_visited.end()) {
          summary.rooms_visited.push_back(name);
        }
      }
      ++k_odom;
      if (on_progress && k_odom % 200 == 0) on_progress(t / end_s);
    }
    if (t == t_scan) {
      const std::vector<Point2> walkers = people_at(t);
      for (size_t li = 0; li < rig.lidars.size(); ++li) {
        const LidarInfo& l = rig.lidars[li];
        Rng rng = Rng::for_stream(config.seed, kLidarStream, k_scan, li);
        const Pose2 sensor = compose(pose, l.pose);
        const Point2 from(sensor.x_m, sensor.y_m);
        ScanRecord scan{t, static_cast<int>(li), std::vector<double>(static_cast<size_t>(l.count))};
        for (int b = 0; b < l.count; ++b) {
          const double angle = sensor.yaw_rad + l.beam_angle_rad(b);
          double r = cast_ray(world.lidar_grid, from, angle, l.range_max_m);
          const Point2 dir(std::cos(angle), std::sin(angle));
          for (const Point2& w : walkers) {
            const double d = ray_disc_distance(from, dir, w, config.world.person_radius_m);
            if (d < l.range_max_m && (std::isnan(r) || d < r)) r = d;
          }
          const double u = rng.uniform();
          if (u < rig.lidar_noise.dropout_probability) {
            r = kNoReturn;
          } else if (u < rig.lidar_noise.dropout_probability + rig.lidar_noise.spurious_probability) {
            r = rng.uniform(l.range_min_m, std::isnan(r) ? l.range_max_m : r);
          } else if (!std::isnan(r)) {
            r += rng.normal(0.0, rig.lidar_noise.range_sigma_m);
          }
          if (!std::isnan(r)) r = round_to_step(r, rig.lidar_noise.resolution_m);
          scan.ranges_m[static_cast<size_t>(b)] = l.valid_range(r) ? r : kNoReturn;
        }
        emit_counted(scan);
        ++summary.scans;
      }
      ++k_scan;
    }
    if (t == t_cam) {
      const std::vector<Point2> walkers = people_at(t);
      for (size_t ci = 0; ci < cameras.size(); ++ci) {
        Rng rng = Rng::for_stream(config.seed, kCameraStream, k_cam, ci);
        const Pose2 cp = compose(pose, cameras[ci].info->pose);
        DetectionsRecord rec{t, static_cast<int>(ci), detector.detect(cameras[ci], cp, walkers, rng)};
        summary.detections += rec.objects.size();
        ++summary.detection_images;
        emit_counted(rec);
        Rng text_rng = Rng::for_stream(config.seed, kTextStream, k_cam, ci);
        TextRecord text{t, static_cast<int>(ci), text_reader.read(cameras[ci], cp, text_rng)};
        if (!text.reads.empty()) {
          summary.text_reads += text.reads.size();
          emit_counted(text);
        }
      }
      ++k_cam;
    }
  }
  summary.duration_s = end_s;
  if (on_progress) on_progress(1.0);
  return summary;
}

SimulationSummary simulate_to_file(const SemanticMap& world_map, const SimulationConfig& config,
                                   const std::filesystem::path& log_path,
                                   const std::function<void(double fraction)>& on_progress) {
  std::optional<LogWriter> writer;
  const SimulationSummary summary = simulate(
      world_map, config, [&](const LogHeader& header) { writer.emplace(log_path, header); },
      [&](const LogRecord& record) { writer->write(record); }, on_progress);
  writer->close();
  return summary;
}

RouteFile load_route(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read the route", {path.string()});
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const nlohmann::ordered_json j = parse_json(text, path.string());
  require_schema(j, "sim-route.schema.json", path.string(), text);
  RouteFile route;
  for (const auto& w : j.at("waypoints"))
    route.waypoints.emplace_back(w[0].get<double>(), w[1].get<double>());
  if (const auto it = j.find("start_yaw"); it != j.end()) route.start_yaw_rad = it->get<double>();
  return route;
}

}  // namespace floorcue::sim
