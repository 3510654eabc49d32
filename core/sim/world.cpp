#include "core/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/common/error.hpp"
#include "core/common/json_text.hpp"
#include "core/common/schema.hpp"
#include "core/localization/distance_field.hpp"

namespace floorcue::sim {

namespace {

using Json = nlohmann::ordered_json;
constexpr int8_t kWall = 100;

// Marks every cell whose centre lies in `r` (and at least the cell holding its centre).
void stamp(OccupancyGrid& g, const Rect& r) {
  const Eigen::Vector2i a = g.world_to_cell({r.x_min_m, r.y_max_m});
  const Eigen::Vector2i b = g.world_to_cell({r.x_max_m, r.y_min_m});
  bool any = false;
  for (int row = std::max(0, a.y()); row <= std::min(g.height_px() - 1, b.y()); ++row) {
    for (int col = std::max(0, a.x()); col <= std::min(g.width_px() - 1, b.x()); ++col) {
      if (r.contains(g.cell_center(col, row))) {
        g.set_value(col, row, kWall);
        any = true;
      }
    }
  }
  const Eigen::Vector2i c = g.world_to_cell(r.center());
  if (!any && g.contains(c.x(), c.y())) g.set_value(c.x(), c.y(), kWall);
}

Rect square(const Point2& c, double half) { return {c.x() - half, c.y() - half, c.x() + half, c.y() + half}; }

// Legs of a table, desk or chair: 5 cm squares inset 5 cm from the corners, and one in the
// middle of each long side longer than 1.6 m.
void stamp_legs(OccupancyGrid& g, const Rect& r) {
  const double inset = std::min({0.05, r.width_m() / 4, r.height_m() / 4});
  const double x0 = r.x_min_m + inset, x1 = r.x_max_m - inset;
  const double y0 = r.y_min_m + inset, y1 = r.y_max_m - inset;
  std::vector<Point2> legs = {{x0, y0}, {x1, y0}, {x0, y1}, {x1, y1}};
  if (r.width_m() > 1.6) legs.insert(legs.end(), {{(x0 + x1) / 2, y0}, {(x0 + x1) / 2, y1}});
  if (r.height_m() > 1.6) legs.insert(legs.end(), {{x0, (y0 + y1) / 2}, {x1, (y0 + y1) / 2}});
  for (const Point2& p : legs) stamp(g, square(p, 0.025));
}

double clipped_normal(Rng& rng, double sigma, double limit) {
  return std::clamp(rng.normal(0.0, sigma), -limit, limit);
}

// A closed door: the line of cells through the door rectangle that continues the wall on
// both sides (the wall is occupied just beyond the rectangle's two ends). Returns false when
// no such line exists (the door stays open).
bool close_door(OccupancyGrid& g, const Rect& r) {
  const Eigen::Vector2i a = g.world_to_cell({r.x_min_m, r.y_max_m});
  const Eigen::Vector2i b = g.world_to_cell({r.x_max_m, r.y_min_m});
  const int c0 = std::max(0, a.x()), c1 = std::min(g.width_px() - 1, b.x());
  const int r0 = std::max(0, a.y()), r1 = std::min(g.height_px() - 1, b.y());
  if (c0 > c1 || r0 > r1) return false;
  auto occupied = [&](int col, int row) {
    return g.contains(col, row) && g.state(col, row) == CellState::kOccupied;
  };
  auto wall_beyond = [&](int col, int row, int dc, int dr) {
    for (int k = 1; k <= 4; ++k) {
      if (occupied(col + k * dc, row + k * dr)) return true;
    }
    return false;
  };
  // Horizontal lines (rows) for a door in a horizontal wall, vertical lines otherwise.
  std::vector<int> rows, cols;
  for (int row = r0; row <= r1; ++row) {
    if (wall_beyond(c0, row, -1, 0) && wall_beyond(c1, row, 1, 0)) rows.push_back(row);
  }
  for (int col = c0; col <= c1; ++col) {
    if (wall_beyond(col, r0, 0, -1) && wall_beyond(col, r1, 0, 1)) cols.push_back(col);
  }
  const bool horizontal = (c1 - c0) >= (r1 - r0);
  const std::vector<int>& lines = horizontal ? rows : cols;
  if (lines.empty()) return false;
  const int line = lines[lines.size() / 2];
  for (int k = horizontal ? c0 : r0; k <= (horizontal ? c1 : r1); ++k) {
    const int col = horizontal ? k : line;
    const int row = horizontal ? line : k;
    if (g.is_free(col, row)) g.set_value(col, row, kWall);
  }
  // Fill the gap up to the walls beyond the rectangle too (a door rectangle may be narrower).
  for (int dir : {-1, 1}) {
    for (int k = 1; k <= 4; ++k) {
      const int col = horizontal ? (dir < 0 ? c0 : c1) + dir * k : line;
      const int row = horizontal ? line : (dir < 0 ? r0 : r1) + dir * k;
      if (!g.contains(col, row) || !g.is_free(col, row)) break;
      g.set_value(col, row, kWall);
    }
  }
  return true;
}

Rect perturb(const Rect& mapped, LidarProfile profile, const WorldConfig& c, Rng& rng) {
  if (profile == LidarProfile::kDoor) return mapped;  // a door is where the gap in the wall is
  double w = mapped.width_m() * (1.0 + clipped_normal(rng, c.size_error_sigma, c.max_size_error));
  double h = mapped.height_m() * (1.0 + clipped_normal(rng, c.size_error_sigma, c.max_size_error));
  Point2 shift = Point2::Zero();
  if (profile == LidarProfile::kFlush) {  // slides along its wall, keeps its depth
    const double s = clipped_normal(rng, c.wall_slide_sigma_m, c.max_shift_m);
    if (mapped.width_m() >= mapped.height_m()) {
      shift.x() = s;
      h = mapped.height_m();
    } else {
      shift.y() = s;
      w = mapped.width_m();
    }
  } else {
    // One draw a statement: the order of a call's arguments is the compiler's (GCC took the
    // second first), and a seed must give the same world with every compiler.
    const double dy = rng.normal(0.0, c.furniture_shift_sigma_m);
    const double dx = rng.normal(0.0, c.furniture_shift_sigma_m);
    shift = Point2(dx, dy);
    if (shift.norm() > c.max_shift_m) shift *= c.max_shift_m / shift.norm();
  }
  // Grown (or shrunk) about the centre, then shifted; exactly the mapped rectangle when both are 0.
  const double dw = (std::max(w, 0.05) - mapped.width_m()) / 2;
  const double dh = (std::max(h, 0.05) - mapped.height_m()) / 2;
  return {mapped.x_min_m + shift.x() - dw, mapped.y_min_m + shift.y() - dh, mapped.x_max_m + shift.x() + dw,
          mapped.y_max_m + shift.y() + dh};
}

// Free cells at a distance from obstacles in [min_m, max_m]: where clutter and unmapped
// objects can stand.
std::vector<Point2> placement_cells(const Level& level, const OccupancyGrid& g, double min_m, double max_m) {
  const DistanceField edt = DistanceField::build(g, EdtObstacles::kOccupied);
  std::vector<Point2> out;
  for (int row = 0; row < g.height_px(); ++row) {
    for (int col = 0; col < g.width_px(); ++col) {
      if (!g.is_free(col, row)) continue;
      const double d = edt.distance_m(col, row);
      if (d < min_m || d > max_m) continue;
      const Point2 p = g.cell_center(col, row);
      if (!level.rooms.empty() && level.rooms_at(p).empty()) continue;
      out.push_back(p);
    }
  }
  return out;
}

LidarProfile profile_from_string(const std::string& s) {
  if (s == "legs") return LidarProfile::kLegs;
  if (s == "flush") return LidarProfile::kFlush;
  if (s == "door") return LidarProfile::kDoor;
  return LidarProfile::kSolid;
}

}  // namespace

const char* to_string(LidarProfile profile) {
  switch (profile) {
    case LidarProfile::kSolid:
      return "solid";
    case LidarProfile::kLegs:
      return "legs";
    case LidarProfile::kFlush:
      return "flush";
    case LidarProfile::kDoor:
      return "door";
  }
  return "solid";
}

std::map<std::string, LidarProfile> WorldConfig::default_profiles() {
  return {{"door", LidarProfile::kDoor},        {"table", LidarProfile::kLegs},
          {"desk", LidarProfile::kLegs},        {"chair", LidarProfile::kLegs},
          {"whiteboard", LidarProfile::kFlush}, {"extinguisher", LidarProfile::kFlush},
          {"person", LidarProfile::kFlush},     {"people", LidarProfile::kFlush}};
}

WorldConfig WorldConfig::exact() {
  WorldConfig c;
  c.furniture_shift_sigma_m = 0.0;
  c.wall_slide_sigma_m = 0.0;
  c.size_error_sigma = 0.0;
  c.missing_fraction = 0.0;
  c.unmapped_fraction = 0.0;
  c.closed_door_fraction = 0.0;
  c.clutter_per_100m2 = 0.0;
  c.people = 0;
  return c;
}

WorldConfig WorldConfig::for_true_map() {
  WorldConfig c;
  const WorldConfig e = exact();
  c.furniture_shift_sigma_m = e.furniture_shift_sigma_m;
  c.wall_slide_sigma_m = e.wall_slide_sigma_m;
  c.size_error_sigma = e.size_error_sigma;
  c.missing_fraction = e.missing_fraction;
  c.unmapped_fraction = e.unmapped_fraction;
  return c;
}

LidarProfile WorldConfig::profile(const std::string& class_name) const {
  const auto it = profiles.find(class_name);
  return it == profiles.end() ? LidarProfile::kSolid : it->second;
}

World make_world(const SemanticMap& map, size_t level_index, const WorldConfig& config, Rng& rng) {
  if (level_index >= map.levels.size()) throw Error("the map has no level " + std::to_string(level_index));
  const Level& level = map.levels[level_index];
  World world;
  world.sight_grid = level.floor_plan.grid;
  // Objects as they really are. Dynamic classes (people, chairs in the paper's map) are
  // not placed from the map: people are simulated as walkers.
  std::vector<const Object*> movable;
  for (const Object& o : level.objects) {
    const ObjectClass* cls = map.find_class(o.class_name);
    if (cls != nullptr && cls->dynamic && config.profile(o.class_name) != LidarProfile::kLegs) continue;
    const LidarProfile profile = config.profile(o.class_name);
    const Rect mapped = o.rect.normalized();
    if (!mapped.valid()) continue;
    if (profile != LidarProfile::kDoor && rng.uniform() < config.missing_fraction) continue;
    world.objects.push_back({o.class_name, perturb(mapped, profile, config, rng), profile, o.id});
    if (profile != LidarProfile::kDoor && profile != LidarProfile::kFlush) movable.push_back(&o);
  }
  // Doors: some closed.
  for (const WorldObject& o : world.objects) {
    if (o.profile == LidarProfile::kDoor && rng.uniform() < config.closed_door_fraction &&
        close_door(world.sight_grid, o.rect)) {
      world.closed_doors.push_back(o.map_object_id);
    }
  }
  world.lidar_grid = world.sight_grid;
  // Objects the map lacks: copies of free-standing mapped objects elsewhere, near walls.
  const OccupancyGrid& g = world.sight_grid;
  const std::vector<Point2> spots = placement_cells(level, g, 0.3, 1.0);
  if (!spots.empty()) {
    const auto extra =
        static_cast<size_t>(std::lround(config.unmapped_fraction * static_cast<double>(movable.size())));
    for (size_t i = 0; i < extra && !movable.empty(); ++i) {
      const Object& like = *movable[rng.below(movable.size())];
      const Rect r = like.rect.normalized();
      const Point2 at = spots[rng.below(spots.size())];
      world.objects.push_back({like.class_name,
                               {at.x() - r.width_m() / 2, at.y() - r.height_m() / 2, at.x() + r.width_m() / 2,
                                at.y() + r.height_m() / 2},
                               config.profile(like.class_name),
                               0});
    }
  }
  for (const WorldObject& o : world.objects) {
    if (o.profile == LidarProfile::kSolid) stamp(world.lidar_grid, o.rect);
    if (o.profile == LidarProfile::kLegs) stamp_legs(world.lidar_grid, o.rect);
  }
  // Clutter: boxes by the walls.
  double free_m2 = 0.0;
  for (int8_t v : g.values()) free_m2 += OccupancyGrid::classify(v) == CellState::kFree ? 1.0 : 0.0;
  free_m2 *= g.resolution_m_per_px() * g.resolution_m_per_px();
  if (!spots.empty()) {
    const auto boxes = static_cast<int>(std::lround(config.clutter_per_100m2 * free_m2 / 100.0));
    for (int i = 0; i < boxes; ++i) {
      const Point2 at = spots[rng.below(spots.size())];
      stamp(world.lidar_grid, square(at, rng.uniform(0.1, 0.3)));
      ++world.clutter_boxes;
    }
  }
  world.drive_grid = world.lidar_grid;
  for (const WorldObject& o : world.objects) {
    if (o.profile == LidarProfile::kLegs) stamp(world.drive_grid, o.rect);
  }
  return world;
}

WorldConfig parse_world_config(std::string_view text, const std::string& file) {
  const Json j = parse_json(text, file);
  require_schema(j, "sim-world.schema.json", file, text);
  WorldConfig c;
  read_if_present(j, "furniture_shift_sigma_m", c.furniture_shift_sigma_m);
  read_if_present(j, "wall_slide_sigma_m", c.wall_slide_sigma_m);
  read_if_present(j, "max_shift_m", c.max_shift_m);
  read_if_present(j, "size_error_sigma", c.size_error_sigma);
  read_if_present(j, "max_size_error", c.max_size_error);
  read_if_present(j, "missing_fraction", c.missing_fraction);
  read_if_present(j, "unmapped_fraction", c.unmapped_fraction);
  read_if_present(j, "closed_door_fraction", c.closed_door_fraction);
  read_if_present(j, "clutter_per_100m2", c.clutter_per_100m2);
  read_if_present(j, "people", c.people);
  read_if_present(j, "person_radius_m", c.person_radius_m);
  read_if_present(j, "person_speed_mps", c.person_speed_mps);
  if (const auto it = j.find("lidar_profiles"); it != j.end()) {
    for (const auto& [name, p] : it->items()) c.profiles[name] = profile_from_string(p.get<std::string>());
  }
  return c;
}

WorldConfig load_world_config(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read the world file", {path.string()});
  std::ostringstream text;
  text << in.rdbuf();
  return parse_world_config(text.str(), path.string());
}

Json to_json(const WorldConfig& c) {
  Json j;
  j["format"] = "floorcue-sim-world";
  j["version"] = 1;
  j["furniture_shift_sigma_m"] = c.furniture_shift_sigma_m;
  j["wall_slide_sigma_m"] = c.wall_slide_sigma_m;
  j["max_shift_m"] = c.max_shift_m;
  j["size_error_sigma"] = c.size_error_sigma;
  j["max_size_error"] = c.max_size_error;
  j["missing_fraction"] = c.missing_fraction;
  j["unmapped_fraction"] = c.unmapped_fraction;
  j["closed_door_fraction"] = c.closed_door_fraction;
  j["clutter_per_100m2"] = c.clutter_per_100m2;
  j["people"] = c.people;
  j["person_radius_m"] = c.person_radius_m;
  j["person_speed_mps"] = c.person_speed_mps;
  Json profiles = Json::object();
  for (const auto& [name, p] : c.profiles) profiles[name] = to_string(p);
  j["lidar_profiles"] = profiles;
  return j;
}

}  // namespace floorcue::sim
