#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/localization/random.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue::sim {

// What a 2D LiDAR about 0.3 m above the floor sees of an object (../shared/notes/
// simulation-realism.md): tables, desks and chairs show their legs, cabinets and the like
// are solid, wall-mounted objects are flush with the wall, a door is the gap in the wall.
enum class LidarProfile { kSolid, kLegs, kFlush, kDoor };
[[nodiscard]] const char* to_string(LidarProfile profile);

// How the simulated world differs from the map (paper Sec. III-B and Sec. IV). The defaults
// are the typical case: free-standing furniture off by a few decimetres, rarely by a metre;
// sizes off by up to 62.5 %; some objects missing or unmapped; people, closed doors, clutter.
struct WorldConfig {
  double furniture_shift_sigma_m = 0.2;  // free-standing objects: Gaussian shift of the centre
  double wall_slide_sigma_m = 0.3;       // wall-mounted objects slide along their long side
  double max_shift_m = 1.25;             // no object moves farther (the paper's worst case)
  double size_error_sigma = 0.15;        // relative, per side (not doors)
  double max_size_error = 0.625;         // the paper's worst case
  double missing_fraction = 0.05;        // mapped objects (not doors) gone from the world
  double unmapped_fraction = 0.05;       // extra objects in the world, copies of mapped ones
  double closed_door_fraction = 0.1;     // doors closed (a wall for the LiDAR and the cameras)
  double clutter_per_100m2 = 1.5;        // boxes (0.2-0.6 m) near walls that the map lacks
  int people = 3;                        // people walking around (0.4 m discs)
  double person_radius_m = 0.2;
  double person_speed_mps = 0.9;
  // Class name -> LiDAR profile; classes not listed are solid.
  std::map<std::string, LidarProfile> profiles = default_profiles();

  [[nodiscard]] static std::map<std::string, LidarProfile> default_profiles();
  // No difference between map and world: objects as mapped, no clutter, no people.
  [[nodiscard]] static WorldConfig exact();
  // For a map that stands for the true world: its objects as mapped, but closed doors,
  // clutter and people as by default.
  [[nodiscard]] static WorldConfig for_true_map();
  [[nodiscard]] LidarProfile profile(const std::string& class_name) const;
};

struct WorldObject {
  std::string class_name;
  Rect rect;
  LidarProfile profile = LidarProfile::kSolid;
  int map_object_id = 0;  // the map object it stands for; 0 = not in the map
};

// The true world of one level: what the sensors see, derived from a map.
struct World {
  OccupancyGrid lidar_grid;  // what a beam hits: walls, closed doors, solid furniture, legs, clutter
  OccupancyGrid sight_grid;  // what hides objects from the cameras: walls and closed doors
  OccupancyGrid drive_grid;  // where the robot cannot be: lidar_grid plus whole tables and desks
  std::vector<WorldObject> objects;
  std::vector<int> closed_doors;  // map object ids
  int clutter_boxes = 0;
};

// The world of `map`'s level `level_index` with the perturbations of `config`, drawn from
// `rng`. A second map file that stands for the true world is passed here with
// WorldConfig::exact() objects (see floorcue simulate --world).
[[nodiscard]] World make_world(const SemanticMap& map, size_t level_index, const WorldConfig& config,
                               Rng& rng);

// Reads a world file (schemas/sim-world.schema.json); every field optional. Errors name the
// file, line and JSON pointer.
[[nodiscard]] WorldConfig parse_world_config(std::string_view text, const std::string& file);
[[nodiscard]] WorldConfig load_world_config(const std::filesystem::path& path);
[[nodiscard]] nlohmann::ordered_json to_json(const WorldConfig& config);

}  // namespace floorcue::sim
