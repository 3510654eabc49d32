#pragma once

// Small logs in the synthetic office for the evaluation tests: short routes, few beams, so
// that a localizer run takes well under a second.

#include <filesystem>
#include <string>
#include <vector>

#include "core/log/log_writer.hpp"
#include "core/map/map_server.hpp"
#include "core/map/native_format.hpp"
#include "tests/core/localization/synthetic_world.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue::test {

// The synthetic office saved as DIR/office.floorcue.json (+ office.png); returns the map path.
inline std::filesystem::path write_office_map(const std::filesystem::path& dir) {
  SemanticMap map = make_office_map(0.1);
  map.levels[0].floor_plan.image = "office.png";
  save_occupancy_image(map.levels[0].floor_plan.grid, dir / "office.png");
  save_semantic_map(map, dir / "office.floorcue.json");
  return dir / "office.floorcue.json";
}

// A log of a robot driving `waypoints` in the office (perfect sensors, 91-beam lidars).
inline std::filesystem::path write_office_log(const std::filesystem::path& path,
                                              const std::vector<Point2>& waypoints, double start_yaw = 0.0) {
  const SemanticMap map = make_office_map(0.1);
  LogWriter w(path, youbot_rig(91));
  simulate_log(map, w.header(), route_trajectory(waypoints, start_yaw, 0.5, 1.0, 20.0), {},
               [&](const LogRecord& r) { w.write(r); });
  w.close();
  return path;
}

// Two short logs: along the corridor and into office A.
inline std::vector<std::filesystem::path> write_office_logs(const std::filesystem::path& dir) {
  return {write_office_log(dir / "corridor.jsonl", {{1, 1}, {4, 1}}),
          write_office_log(dir / "office-a.jsonl.gz", {{2, 1}, {2, 3.5}}, 1.57)};
}

// localizer.json that tracks from `pose` (a tracking evaluation, so runs succeed).
inline std::filesystem::path write_tracking_config(const std::filesystem::path& path, const Pose2& pose) {
  write_text(path, "{\"initial_pose\": {\"pose\": [" + std::to_string(pose.x_m) + ", " +
                       std::to_string(pose.y_m) + ", " + std::to_string(pose.yaw_rad) +
                       "], \"std\": [0.05, 0.05, 0.02]}}\n");
  return path;
}

// MAP_B of the compare tests: the office with its corridor renamed (the same geometry and objects).
inline std::filesystem::path write_renamed_copy(const std::filesystem::path& map_a,
                                                const std::filesystem::path& map_b) {
  SemanticMap b = load_semantic_map(map_a);
  b.levels[0].find_room(1)->name = "hall";
  save_semantic_map(b, map_b);
  return map_b;
}

}  // namespace floorcue::test
