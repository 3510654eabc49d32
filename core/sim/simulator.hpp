#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/log/log_records.hpp"
#include "core/map/semantic_map.hpp"
#include "core/sim/sensor_rig.hpp"
#include "core/sim/world.hpp"

namespace floorcue::sim {

struct SimulationConfig {
  SensorRig rig = youbot_rig();
  WorldConfig world;
  uint64_t seed = 1;
  double duration_s = 120.0;  // the log ends after this long or when the route ends
  size_t level = 0;
  // The route: waypoints to visit in order (the first is the start), or, when empty,
  // `random_goals` random places in random rooms, from a random start.
  std::vector<Point2> waypoints;
  int random_goals = 10;
  // A random route that is a tour first: every room reachable from the start, nearest first,
  // as the paper's R1-R11 "traverse all the rooms" of their floor; random goals fill the rest.
  bool tour = false;
  std::optional<Point2> start;  // a random route's start (default: random); its yaw is random
  double start_yaw_rad = 0.0;   // with waypoints; a random route starts with a random yaw
};

struct SimulationSummary {
  double duration_s = 0.0;
  double distance_m = 0.0;
  size_t records = 0;
  size_t scans = 0;
  size_t detection_images = 0;
  size_t detections = 0;
  size_t text_reads = 0;  // strings read off signs (and text on none), in text records
  size_t closed_doors = 0;
  size_t world_objects = 0;
  int clutter_boxes = 0;
  std::vector<std::string> rooms_visited;  // names, in order of first visit
  // With a tour: the rooms it plans to visit, and how long it takes at the rig's speed (the
  // tour is cut short when the duration is shorter).
  size_t tour_rooms = 0;
  double tour_s = 0.0;
};

// Simulates one run of the robot of `config.rig` through the world made from `world_map`
// (the map itself, perturbed by `config.world`, or a second map that stands for the true
// world) and passes the log v1 records to `emit` in time order: odometry with drift, LiDAR
// scans ray-cast against walls, closed doors, furniture as the LiDAR sees it, clutter and
// people, object detections of what is in view and in line of sight, and the ground truth.
// The header (first argument of `on_header`) carries the rig. Same inputs, same records.
SimulationSummary simulate(const SemanticMap& world_map, const SimulationConfig& config,
                           const std::function<void(const LogHeader&)>& on_header,
                           const std::function<void(const LogRecord&)>& emit,
                           const std::function<void(double fraction)>& on_progress = {});

// simulate() into a log file (.jsonl or .jsonl.gz), written atomically.
SimulationSummary simulate_to_file(const SemanticMap& world_map, const SimulationConfig& config,
                                   const std::filesystem::path& log_path,
                                   const std::function<void(double fraction)>& on_progress = {});

// Reads a route file (schemas/sim-route.schema.json): {"format": "floorcue-sim-route",
// "version": 1, "waypoints": [[x, y], ...], "start_yaw": 0}. Errors name file, line, pointer.
struct RouteFile {
  std::vector<Point2> waypoints;
  double start_yaw_rad = 0.0;
};
[[nodiscard]] RouteFile load_route(const std::filesystem::path& path);

}  // namespace floorcue::sim
