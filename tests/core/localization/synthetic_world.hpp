#pragma once

// A small synthetic office for the localizer's tests and benchmark: a floor plan with a
// corridor and three rooms (two offices of identical geometry, so that LiDAR alone cannot
// tell them apart, and a kitchen), objects of the paper's classes, a brute-force visibility
// map (the plain ray marching of the paper's Sec. III-D: the test "fake" of core/visibility),
// the YouBot rig, and a simulator of perfect sensors along a route.

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <vector>

#include "core/localization/bearing_masks.hpp"
#include "core/localization/distance_field.hpp"
#include "core/log/log_records.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue::test {

inline void fill_rect(OccupancyGrid& g, double x0, double y0, double x1, double y1, int8_t v) {
  for (int row = 0; row < g.height_px(); ++row) {
    for (int col = 0; col < g.width_px(); ++col) {
      const Point2 c = g.cell_center(col, row);
      if (c.x() >= x0 && c.x() <= x1 && c.y() >= y0 && c.y() <= y1) g.set_value(col, row, v);
    }
  }
}

inline Polygon rect_polygon(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// 12 m x 8 m: corridor y in [0, 2]; office A x in [0, 4], office B x in [4, 8], kitchen
// x in [8, 12], all y in [2, 8]; 0.1 m walls; 1 m doors from the corridor into each room.
inline SemanticMap make_office_map(double resolution_m = 0.05) {
  SemanticMap map;
  map.name = "synthetic-office";
  map.classes = default_classes();
  map.categories = default_categories();
  Level level;
  level.id = "0";
  level.name = "ground";
  const double margin = 0.5;
  const int w = static_cast<int>(std::lround((12.0 + 2 * margin) / resolution_m));
  const int h = static_cast<int>(std::lround((8.0 + 2 * margin) / resolution_m));
  OccupancyGrid g(w, h, resolution_m, {-margin, -margin}, -1);
  fill_rect(g, -0.1, -0.1, 12.1, 8.1, 100);
  fill_rect(g, 0.0, 0.0, 12.0, 8.0, 0);
  fill_rect(g, 0.0, 1.95, 12.0, 2.05, 100);  // corridor wall
  fill_rect(g, 3.95, 2.0, 4.05, 8.0, 100);   // A | B
  fill_rect(g, 7.95, 2.0, 8.05, 8.0, 100);   // B | kitchen
  for (double door_x : {1.5, 5.5, 9.5}) fill_rect(g, door_x, 1.9, door_x + 1.0, 2.1, 0);
  level.floor_plan.grid = g;
  level.floor_plan.params.resolution_m_per_px = resolution_m;
  level.floor_plan.params.origin_x_m = -margin;
  level.floor_plan.params.origin_y_m = -margin;
  level.rooms = {{1, "corridor", "corridor", rect_polygon(0, 0, 12, 2)},
                 {2, "office A", "office", rect_polygon(0, 2, 4, 8)},
                 {3, "office B", "office", rect_polygon(4, 2, 8, 8)},
                 {4, "kitchen", "kitchen", rect_polygon(8, 2, 12, 8)}};
  int id = 1;
  auto add = [&](const char* cls, double x0, double y0, double x1, double y1) {
    level.objects.push_back({id++, cls, {x0, y0, x1, y1}});
  };
  for (double door_x : {1.5, 5.5, 9.5}) add("door", door_x, 1.9, door_x + 1.0, 2.1);
  add("desk", 0.2, 6.8, 1.8, 7.8);          // office A: desk top left
  add("whiteboard", 3.7, 3.0, 3.9, 5.0);    // office A: on the right wall
  add("desk", 6.2, 6.8, 7.8, 7.8);          // office B: desk top right
  add("storage", 4.2, 2.3, 4.8, 3.3);       // office B: bottom left
  add("sink", 10.0, 7.6, 11.0, 7.9);        // kitchen
  add("oven", 11.6, 4.0, 11.9, 5.0);
  add("plant", 11.5, 0.2, 11.9, 0.6);       // corridor, east end
  add("extinguisher", 0.1, 0.8, 0.3, 1.2);  // corridor, west end
  map.levels.push_back(std::move(level));
  return map;
}

// Per cell, a bitmask of the classes whose objects cover the cell centre.
inline std::vector<uint32_t> class_coverage(const SemanticMap& map, const Level& level) {
  const OccupancyGrid& g = level.floor_plan.grid;
  std::vector<uint32_t> cover(static_cast<size_t>(g.width_px()) * static_cast<size_t>(g.height_px()), 0);
  for (const Object& o : level.objects) {
    const int cls = map.class_index(o.class_name);
    if (cls < 0 || map.classes[static_cast<size_t>(cls)].dynamic) continue;
    const Rect r = o.rect.normalized();
    for (int row = 0; row < g.height_px(); ++row) {
      for (int col = 0; col < g.width_px(); ++col) {
        if (r.contains(g.cell_center(col, row))) cover[g.index(col, row)] |= 1U << cls;
      }
    }
  }
  return cover;
}

// The paper's visibility construction by plain ray marching (half-cell steps) from every
// free cell in every bin direction, while the cells are free: an object's class is visible
// in the bin when the ray passes over it.
inline BearingMasks brute_force_visibility(const SemanticMap& map, size_t level_index = 0, int bins = 36) {
  const Level& level = map.levels[level_index];
  const OccupancyGrid& g = level.floor_plan.grid;
  const std::vector<uint32_t> cover = class_coverage(map, level);
  BearingMasks masks(g.width_px(), g.height_px(), bins, static_cast<int>(map.classes.size()));
  const double res = g.resolution_m_per_px();
  for (int row = 0; row < g.height_px(); ++row) {
    for (int col = 0; col < g.width_px(); ++col) {
      if (!g.is_free(col, row)) continue;
      const Point2 c = g.cell_center(col, row);
      std::vector<uint64_t> m(map.classes.size(), 0);
      for (int k = 0; k < bins; ++k) {
        const double a = masks.bin_angle_rad(k);
        const Point2 step = Point2(std::cos(a), std::sin(a)) * (res / 2);
        for (Point2 p = c + step;; p += step) {
          const Eigen::Vector2i cell = g.world_to_cell(p);
          if (!g.is_free(cell.x(), cell.y())) break;
          for (uint32_t bitsleft = cover[g.index(cell.x(), cell.y())]; bitsleft != 0; bitsleft &= bitsleft - 1) {
            m[static_cast<size_t>(std::countr_zero(bitsleft))] |= uint64_t{1} << k;
          }
        }
      }
      for (size_t cls = 0; cls < m.size(); ++cls) masks.set(col, row, static_cast<int>(cls), m[cls]);
    }
  }
  return masks;
}

// The real robot of ../shared/data/hsmcl-sensors: two 1041-beam lidars over +-2.2689 rad and
// four cameras at yaw 0, -pi/2, pi, pi/2.
inline LogHeader youbot_rig(int beams = 1041) {
  LogHeader h;
  h.robot = "youbot (synthetic)";
  h.lidars = {{"front", {0.25, 0.155, 0.785}, -2.268928050994873, 2.268928050994873, beams, 0.05, 30.0},
              {"rear", {-0.25, -0.155, -2.356}, -2.268928050994873, 2.268928050994873, beams, 0.05, 30.0}};
  h.cameras = {{"cam0", 640, 480, 614.657, 614.308, 326.678, 242.256, {0, 0, 0}},
               {"cam1", 640, 480, 380.070, 379.661, 324.473, 237.785, {0, 0, -std::numbers::pi / 2}},
               {"cam2", 640, 480, 380.070, 379.661, 324.473, 237.785, {0, 0, std::numbers::pi}},
               {"cam3", 640, 480, 380.070, 379.661, 324.473, 237.785, {0, 0, std::numbers::pi / 2}}};
  return h;
}

// Ray cast by sphere tracing on the distance field: range to the first obstacle cell, or
// NaN (no return) beyond max_range.
inline double cast_ray(const OccupancyGrid& g, const DistanceField& edt, Point2 p, double angle, double max_range) {
  const Point2 dir(std::cos(angle), std::sin(angle));
  const double res = g.resolution_m_per_px();
  double r = 0.0;
  while (r < max_range) {
    const Point2 q = p + r * dir;
    const Eigen::Vector2i c = g.world_to_cell(q);
    if (!g.contains(c.x(), c.y())) return std::numeric_limits<double>::quiet_NaN();
    if (g.state(c.x(), c.y()) == CellState::kOccupied) return r;
    const double d = static_cast<double>(edt.distance_m(c.x(), c.y()));
    r += std::max(res * 0.5, d - res);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

inline bool line_of_sight(const OccupancyGrid& g, const Point2& from, const Rect& target) {
  const Point2 to = target.center();
  const double len = (to - from).norm();
  const double step = g.resolution_m_per_px() / 2;
  for (double s = 0.0; s < len; s += step) {
    const Point2 p = from + (to - from) * (s / len);
    if (target.contains(p)) return true;
    const Eigen::Vector2i c = g.world_to_cell(p);
    if (!g.is_free(c.x(), c.y())) return false;
  }
  return true;
}

struct SimRates {
  double odom_hz = 20.0;
  double scan_hz = 10.0;
  double camera_hz = 5.0;
  double max_detection_range_m = 8.0;
};

// Perfect sensors along `trajectory` (true poses sampled at the odometry rate; odometry =
// truth, starting at the first pose). Records are passed to `emit` in time order.
inline void simulate_log(const SemanticMap& map, const LogHeader& rig, const std::vector<Pose2>& trajectory,
                         const SimRates& rates, const std::function<void(const LogRecord&)>& emit) {
  const Level& level = map.levels[0];
  const OccupancyGrid& g = level.floor_plan.grid;
  const DistanceField edt = DistanceField::build(g, EdtObstacles::kOccupied);
  const int scan_every = std::max(1, static_cast<int>(std::lround(rates.odom_hz / rates.scan_hz)));
  const int camera_every = std::max(1, static_cast<int>(std::lround(rates.odom_hz / rates.camera_hz)));
  for (size_t i = 0; i < trajectory.size(); ++i) {
    const double t = static_cast<double>(i) / rates.odom_hz;
    const Pose2& truth = trajectory[i];
    emit(OdomRecord{t, between(trajectory[0], truth)});
    emit(GroundTruthRecord{t, truth});
    if (i % static_cast<size_t>(scan_every) == 0) {
      for (size_t k = 0; k < rig.lidars.size(); ++k) {
        const LidarInfo& l = rig.lidars[k];
        const Pose2 sensor = compose(truth, l.pose);
        ScanRecord scan{t, static_cast<int>(k), std::vector<double>(static_cast<size_t>(l.count))};
        for (int b = 0; b < l.count; ++b) {
          scan.ranges_m[static_cast<size_t>(b)] =
              cast_ray(g, edt, {sensor.x_m, sensor.y_m}, sensor.yaw_rad + l.beam_angle_rad(b), l.range_max_m);
        }
        emit(scan);
      }
    }
    if (i % static_cast<size_t>(camera_every) != 0) continue;
    for (size_t k = 0; k < rig.cameras.size(); ++k) {
      const CameraInfo& cam = rig.cameras[k];
      const Pose2 cp = compose(truth, cam.pose);
      const double half_fov = std::atan2(cam.cx_px, cam.fx_px);
      DetectionsRecord det{t, static_cast<int>(k), {}};
      for (const Object& o : level.objects) {
        const Rect r = o.rect.normalized();
        const Point2 from(cp.x_m, cp.y_m);
        const Point2 d = r.center() - from;
        const double center_bearing = wrap_angle(std::atan2(d.y(), d.x()) - cp.yaw_rad);
        if (std::abs(center_bearing) > half_fov || d.norm() > rates.max_detection_range_m) continue;
        if (!line_of_sight(g, from, r)) continue;
        double lo = center_bearing, hi = center_bearing;
        for (const Point2& c : rect_polygon(r.x_min_m, r.y_min_m, r.x_max_m, r.y_max_m)) {
          const double a = wrap_angle(std::atan2(c.y() - cp.y_m, c.x() - cp.x_m) - cp.yaw_rad);
          lo = std::min(lo, a);
          hi = std::max(hi, a);
        }
        lo = std::max(lo, -half_fov);
        hi = std::min(hi, half_fov);
        det.objects.push_back({o.class_name, 0.9,
                               {cam.cx_px - cam.fx_px * std::tan(hi), 100.0, cam.cx_px - cam.fx_px * std::tan(lo), 300.0}});
      }
      emit(det);
    }
  }
}

// Poses every 1/rate_hz s along the waypoints: turn in place towards the next waypoint at
// `turn_rad_s`, then drive straight at `speed_mps`.
inline std::vector<Pose2> route_trajectory(const std::vector<Point2>& waypoints, double start_yaw, double speed_mps,
                                           double turn_rad_s, double rate_hz) {
  std::vector<Pose2> out;
  if (waypoints.empty()) return out;
  Pose2 p{waypoints[0].x(), waypoints[0].y(), start_yaw};
  out.push_back(p);
  const double dt = 1.0 / rate_hz;
  for (size_t w = 1; w < waypoints.size(); ++w) {
    const Point2 d = waypoints[w] - Point2(p.x_m, p.y_m);
    const double heading = std::atan2(d.y(), d.x());
    while (std::abs(wrap_angle(heading - p.yaw_rad)) > 1e-9) {
      const double e = wrap_angle(heading - p.yaw_rad);
      p.yaw_rad = wrap_angle(p.yaw_rad + std::clamp(e, -turn_rad_s * dt, turn_rad_s * dt));
      out.push_back(p);
    }
    const double len = d.norm();
    const int steps = std::max(1, static_cast<int>(std::ceil(len / (speed_mps * dt))));
    const Point2 start(p.x_m, p.y_m);
    for (int s = 1; s <= steps; ++s) {
      const Point2 q = start + d * (static_cast<double>(s) / steps);
      p.x_m = q.x();
      p.y_m = q.y();
      out.push_back(p);
    }
  }
  return out;
}

// The office world of the localizer tests, made once per test process: the map at 0.1 m, its
// brute-force visibility and a 181-beam YouBot rig.
struct OfficeWorld {
  SemanticMap map = make_office_map(0.1);
  BearingMasks visibility = brute_force_visibility(map);
  LogHeader rig = youbot_rig(181);
};
inline const OfficeWorld& office_world() {
  static const OfficeWorld w;
  return w;
}

// The log of a drive through `waypoints` of office_world() (route_trajectory: 0.5 m/s, 1 rad/s,
// 20 Hz poses).
inline std::vector<LogRecord> simulate_office_route(const std::vector<Point2>& waypoints, double start_yaw) {
  std::vector<LogRecord> out;
  const auto traj = route_trajectory(waypoints, start_yaw, 0.5, 1.0, 20.0);
  simulate_log(office_world().map, office_world().rig, traj, {},
               [&](const LogRecord& r) { out.push_back(r); });
  return out;
}

}  // namespace floorcue::test
