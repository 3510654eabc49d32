#include "core/sim/world.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/error.hpp"
#include "core/common/json_text.hpp"
#include "core/sim/ray_cast.hpp"
#include "tests/core/localization/synthetic_world.hpp"

namespace floorcue::sim {
namespace {

const Object* mapped(const Level& level, int id) { return level.find_object(id); }

// Over many seeds: doors never move, nothing moves more than max_shift_m, sizes stay within
// the paper's 62.5 %, and wall-mounted objects keep their depth (they slide along the wall).
TEST(World, PerturbationsStayWithinThePapersBounds) {
  const SemanticMap map = test::make_office_map();
  const Level& level = map.levels[0];
  WorldConfig c;
  c.furniture_shift_sigma_m = 0.8;  // large, to reach the clamps
  c.size_error_sigma = 0.5;
  c.wall_slide_sigma_m = 1.0;
  c.unmapped_fraction = 0.0;
  int moved = 0;
  for (uint64_t seed = 1; seed <= 200; ++seed) {
    Rng rng(seed);
    const World w = make_world(map, 0, c, rng);
    for (const WorldObject& o : w.objects) {
      const Object* m = mapped(level, o.map_object_id);
      ASSERT_NE(m, nullptr);
      const Rect r = m->rect.normalized();
      if (o.profile == LidarProfile::kDoor) {
        EXPECT_EQ(o.rect, r) << "doors are where the gap is";
        continue;
      }
      EXPECT_LE((o.rect.center() - r.center()).norm(), c.max_shift_m + 1e-9);
      EXPECT_LE(std::abs(o.rect.width_m() / r.width_m() - 1.0), c.max_size_error + 1e-9);
      EXPECT_LE(std::abs(o.rect.height_m() / r.height_m() - 1.0), c.max_size_error + 1e-9);
      if (o.profile == LidarProfile::kFlush) {
        const bool vertical = r.height_m() > r.width_m();
        EXPECT_NEAR(vertical ? o.rect.width_m() : o.rect.height_m(), vertical ? r.width_m() : r.height_m(),
                    1e-9);
        EXPECT_NEAR(vertical ? o.rect.center().x() : o.rect.center().y(),
                    vertical ? r.center().x() : r.center().y(), 1e-9);
      }
      if ((o.rect.center() - r.center()).norm() > 0.01) ++moved;
    }
  }
  EXPECT_GT(moved, 500);
}

TEST(World, ExactWorldIsTheMap) {
  const SemanticMap map = test::make_office_map();
  Rng rng(3);
  const World w = make_world(map, 0, WorldConfig::exact(), rng);
  ASSERT_EQ(w.objects.size(), map.levels[0].objects.size());
  for (size_t i = 0; i < w.objects.size(); ++i)
    EXPECT_EQ(w.objects[i].rect, map.levels[0].objects[i].rect.normalized());
  EXPECT_EQ(w.sight_grid.values(), map.levels[0].floor_plan.grid.values());
  EXPECT_TRUE(w.closed_doors.empty());
  EXPECT_EQ(w.clutter_boxes, 0);
}

// What the LiDAR sees of furniture (../shared/notes/simulation-realism.md): a desk shows its
// legs (a beam passes between them), storage is solid, a whiteboard adds nothing.
TEST(World, TheLidarSeesLegsOfDesksAndSolidCabinets) {
  const SemanticMap map = test::make_office_map();
  Rng rng(3);
  const World w = make_world(map, 0, WorldConfig::exact(), rng);
  // Office A's desk spans x [0.2, 1.8], y [6.8, 7.8]: a beam at y = 7.3 from x = 3 westwards
  // passes under it and hits the west wall at x = 0.
  EXPECT_NEAR(cast_ray(w.lidar_grid, {3.0, 7.3}, std::numbers::pi, 30.0), 3.0, 0.06);
  // ... and the robot cannot drive there.
  const Eigen::Vector2i under = w.drive_grid.world_to_cell({1.0, 7.3});
  EXPECT_FALSE(w.drive_grid.is_free(under.x(), under.y()));
  // Office B's storage spans x [4.2, 4.8], y [2.3, 3.3]: solid.
  EXPECT_NEAR(cast_ray(w.lidar_grid, {6.0, 2.8}, std::numbers::pi, 30.0), 1.2, 0.06);
  // Office A's whiteboard (x [3.7, 3.9], on the east wall) is not an obstacle.
  EXPECT_NEAR(cast_ray(w.lidar_grid, {2.0, 4.0}, 0.0, 30.0), 1.95, 0.06);
}

TEST(World, ClosedDoorsAreWalls) {
  const SemanticMap map = test::make_office_map();
  WorldConfig c = WorldConfig::exact();
  c.closed_door_fraction = 1.0;
  Rng rng(1);
  const World w = make_world(map, 0, c, rng);
  EXPECT_EQ(w.closed_doors.size(), 3U);
  for (double door_x : {2.0, 6.0, 10.0}) {
    // From the corridor straight north through the door's middle: the door stops the beam.
    const double r = cast_ray(w.lidar_grid, {door_x, 1.0}, std::numbers::pi / 2, 30.0);
    EXPECT_LT(r, 1.2) << door_x;
    EXPECT_LT(cast_ray(w.sight_grid, {door_x, 1.0}, std::numbers::pi / 2, 30.0), 1.2);
  }
  // Open: the beam goes through the door to the far wall at y = 8.
  Rng rng2(1);
  const World open = make_world(map, 0, WorldConfig::exact(), rng2);
  EXPECT_GT(cast_ray(open.lidar_grid, {6.0, 1.0}, std::numbers::pi / 2, 30.0), 6.5);
}

TEST(World, SameSeedSameWorld) {
  const SemanticMap map = test::make_office_map();
  WorldConfig c;
  c.closed_door_fraction = 0.5;
  Rng a(9), b(9), other(10);
  const World wa = make_world(map, 0, c, a);
  const World wb = make_world(map, 0, c, b);
  const World wc = make_world(map, 0, c, other);
  EXPECT_EQ(wa.lidar_grid.values(), wb.lidar_grid.values());
  EXPECT_EQ(wa.objects.size(), wb.objects.size());
  EXPECT_NE(wa.lidar_grid.values(), wc.lidar_grid.values());
}

TEST(World, ConfigRoundTripAndErrors) {
  WorldConfig c;
  c.people = 7;
  c.profiles["sofa"] = LidarProfile::kLegs;
  const std::string text = dump_canonical(to_json(c));
  const WorldConfig back = parse_world_config(text, "world.json");
  EXPECT_EQ(back.people, 7);
  EXPECT_EQ(back.profile("sofa"), LidarProfile::kLegs);
  EXPECT_EQ(dump_canonical(to_json(back)), text);
  try {
    (void)parse_world_config(R"({"format": "floorcue-sim-world", "version": 1, "people": -1})", "world.json");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/people"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace floorcue::sim
