// The project's example map (maps/demo-office, made by its generate.py): it loads, is canonical,
// and has the properties its README promises.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "core/common/atomic_write.hpp"
#include "core/map/map_server.hpp"
#include "core/map/native_format.hpp"
#include "core/render/map_render.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

std::filesystem::path demo_dir() { return test::source_dir() / "maps/demo-office"; }
SemanticMap demo_map() { return load_semantic_map(demo_dir() / "demo-office.floorcue.json"); }

// Class name -> count of the stable (non-dynamic) objects whose centre lies in the room.
std::map<std::string, int> static_classes_in(const SemanticMap& map, const Level& level, const Room& room) {
  std::map<std::string, int> counts;
  for (const Object& o : level.objects) {
    const ObjectClass* c = map.find_class(o.class_name);
    if (c == nullptr || c->dynamic) continue;
    if (contains(room.region, o.rect.normalized().center())) ++counts[o.class_name];
  }
  return counts;
}

TEST(DemoOfficeMap, LoadsWithEveryReferenceResolved) {
  const SemanticMap map = demo_map();
  ASSERT_EQ(map.levels.size(), 1u);
  const Level& level = map.levels[0];
  EXPECT_EQ(level.floor_plan.grid.width_px(), 355);
  EXPECT_EQ(level.floor_plan.grid.height_px(), 272);
  EXPECT_EQ(level.rooms.size(), 9u);
  EXPECT_EQ(map.classes.size(), 14u);
  for (const Room& r : level.rooms) EXPECT_GE(map.category_index(r.category), 0) << r.name;
  for (const Object& o : level.objects) {
    EXPECT_NE(map.find_class(o.class_name), nullptr) << o.id;
    EXPECT_TRUE(o.rect.valid()) << o.id;
  }
}

TEST(DemoOfficeMap, FileIsInCanonicalForm) {
  const auto path = demo_dir() / "demo-office.floorcue.json";
  EXPECT_EQ(to_canonical_text(demo_map()), read_file(path)) << "run: floorcue fmt " << path;
}

TEST(DemoOfficeMap, YamlAgreesWithTheMapFile) {
  const MapServerParams yaml = load_map_server_yaml(demo_dir() / "demo-office.yaml");
  EXPECT_EQ(yaml, demo_map().levels[0].floor_plan.params);
}

TEST(DemoOfficeMap, FloorPlanIsTheSameTurnedBy180Degrees) {
  const SemanticMap map = demo_map();
  const OccupancyGrid& g = map.levels[0].floor_plan.grid;
  for (int row = 0; row < g.height_px(); ++row) {
    for (int col = 0; col < g.width_px(); ++col) {
      ASSERT_EQ(g.value(col, row), g.value(g.width_px() - 1 - col, g.height_px() - 1 - row))
          << col << "," << row;
    }
  }
}

TEST(DemoOfficeMap, RoomsOffTheCorridorAreCongruent4By5Metres) {
  const SemanticMap map = demo_map();
  for (const Room& r : map.levels[0].rooms) {
    if (r.category == "corridor") continue;
    const Rect box = bounding_box(r.region);
    EXPECT_EQ(r.region.size(), 4u) << r.name;
    EXPECT_NEAR(box.width_m(), 4.0, 1e-9) << r.name;
    EXPECT_NEAR(box.height_m(), 5.0, 1e-9) << r.name;
  }
}

// Stronger than different multisets: the sets of stable classes differ, so no room depends
// on counting objects to be told apart.
TEST(DemoOfficeMap, EveryRoomHasADifferentSetOfStableClasses) {
  const SemanticMap map = demo_map();
  const Level& level = map.levels[0];
  auto class_set = [&](const Room& r) {
    std::set<std::string> names;
    for (const auto& [name, n] : static_classes_in(map, level, r)) names.insert(name);
    return names;
  };
  for (size_t i = 0; i < level.rooms.size(); ++i) {
    const auto a = class_set(level.rooms[i]);
    EXPECT_FALSE(a.empty()) << level.rooms[i].name;
    for (size_t j = i + 1; j < level.rooms.size(); ++j) {
      EXPECT_NE(a, class_set(level.rooms[j]))
          << level.rooms[i].name << " and " << level.rooms[j].name << " have the same stable classes";
    }
  }
}

// A door fills a wall gap exactly: its cells are free, the cells just past its ends are wall,
// and just past its faces lie two different rooms.
TEST(DemoOfficeMap, DoorsFillTheWallGapsBetweenTwoRooms) {
  const SemanticMap map = demo_map();
  const Level& level = map.levels[0];
  const OccupancyGrid& g = level.floor_plan.grid;
  int doors = 0;
  for (const Object& o : level.objects) {
    if (o.class_name != "door") continue;
    ++doors;
    const Rect r = o.rect;
    const Point2 c = r.center();
    const bool horizontal = r.width_m() > r.height_m();
    const Point2 along = horizontal ? Point2(1.0, 0.0) : Point2(0.0, 1.0);
    const Point2 across = horizontal ? Point2(0.0, 1.0) : Point2(1.0, 0.0);
    const double half_long = (horizontal ? r.width_m() : r.height_m()) / 2.0;
    const double half_thin = (horizontal ? r.height_m() : r.width_m()) / 2.0;
    for (double t = -half_long + 0.025; t < half_long; t += 0.05) {
      const Eigen::Vector2i cell = g.world_to_cell(c + along * t);
      EXPECT_TRUE(g.is_free(cell.x(), cell.y())) << "door " << o.id;
    }
    for (const double side : {-1.0, 1.0}) {
      const Eigen::Vector2i wall = g.world_to_cell(c + along * side * (half_long + 0.025));
      EXPECT_EQ(g.state(wall.x(), wall.y()), CellState::kOccupied) << "door " << o.id;
    }
    const auto before = level.rooms_at(c - across * (half_thin + 0.1));
    const auto after = level.rooms_at(c + across * (half_thin + 0.1));
    ASSERT_EQ(before.size(), 1u) << "door " << o.id;
    ASSERT_EQ(after.size(), 1u) << "door " << o.id;
    EXPECT_NE(before[0], after[0]) << "door " << o.id;
  }
  EXPECT_EQ(doors, 8);
}

TEST(DemoOfficeMap, Renders) {
  const SemanticMap map = demo_map();
  const cv::Mat image = render_map(map, map.levels[0]);
  EXPECT_GT(image.cols, 355 * 2);
  EXPECT_GT(image.rows, 272 * 2);
}

}  // namespace
}  // namespace floorcue
