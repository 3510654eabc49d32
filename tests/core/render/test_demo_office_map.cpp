// The project's example map (maps/demo-office, made by its generate.py): it loads, is canonical,
// and has the properties its README promises.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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

Rgb at_px(const cv::Mat& image, int x, int y) {
  const cv::Vec3b v = image.at<cv::Vec3b>(y, x);
  return {v[2], v[1], v[0]};
}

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

// The tint of a room on white at alpha round(0.3 * 255) = 77 (docs: (c * 77 + 255 * 178 + 127) /
// 255), by category, from the palette (66, 146, 198), (254, 178, 76), (65, 171, 93),
// (221, 52, 151) of office, corridor, kitchen, meeting (the map's category order).
const std::map<std::string, Rgb> kTint = {{"office", {198, 222, 238}},
                                          {"corridor", {255, 232, 201}},
                                          {"kitchen", {198, 230, 206}},
                                          {"meeting", {245, 194, 224}}};

TEST(DemoOfficeMap, RendersRoomsInTheirCategoryTintsDoorsInTheirColourAndALegend) {
  const SemanticMap map = demo_map();
  const Level& level = map.levels[0];
  const OccupancyGrid& g = level.floor_plan.grid;
  RenderOptions o;  // scale 2, legend, room labels; no title, so the map lies at (10, 10)
  o.title = false;
  const cv::Mat image = render_map(map, level, o);
  ASSERT_GT(image.cols, 10 + 355 * 2 + 10);
  ASSERT_GT(image.rows, 10 + 272 * 2 + 10);
  const auto pixel = [&](const Point2& p) {
    const Eigen::Vector2i c = g.world_to_cell(p);
    const cv::Vec3b v = image.at<cv::Vec3b>(10 + 2 * c.y(), 10 + 2 * c.x());
    return Rgb{v[2], v[1], v[0]};
  };
  // Every room's free space, on a 0.2 m lattice, away from its objects (0.15 m) and from its
  // label at the centre (1.3 m wide, 0.45 m high each side): its category's tint.
  for (const Room& r : level.rooms) {
    const Rect box = bounding_box(r.region);
    const Point2 label = box.center();
    int checked = 0;
    int wrong = 0;
    for (double x = box.x_min_m + 0.1; x < box.x_max_m; x += 0.2) {
      for (double y = box.y_min_m + 0.1; y < box.y_max_m; y += 0.2) {
        const Point2 p(x, y);
        if (std::abs(x - label.x()) < 1.3 && std::abs(y - label.y()) < 0.45) continue;
        const Eigen::Vector2i c = g.world_to_cell(p);
        if (!g.is_free(c.x(), c.y())) continue;
        const bool near_object =
            std::any_of(level.objects.begin(), level.objects.end(), [&](const Object& ob) {
              const Rect n = ob.rect.normalized();
              return x > n.x_min_m - 0.15 && x < n.x_max_m + 0.15 && y > n.y_min_m - 0.15 &&
                     y < n.y_max_m + 0.15;
            });
        // Signs: a 0.4 m plaque on the wall and a 0.45 m arrow into the corridor.
        const bool near_sign = std::any_of(level.signs.begin(), level.signs.end(), [&](const Sign& s) {
          return std::abs(x - s.position.x()) < 0.35 && std::abs(y - s.position.y()) < 0.6;
        });
        if (near_object || near_sign) continue;
        ++checked;
        wrong += pixel(p) == kTint.at(r.category) ? 0 : 1;
      }
    }
    EXPECT_GT(checked, 100) << r.name;
    EXPECT_EQ(wrong, 0) << r.name << ": " << wrong << " of " << checked << " points not in the " << r.category
                        << " tint";
  }
  // The doors lie in wall gaps, in no room: at their centres the door colour (214, 39, 40) at
  // alpha round(0.35 * 255) = 89 over white, (c * 89 + 255 * 166 + 127) / 255 = (241, 180, 180).
  // A wall cell is black.
  for (const Object& ob : level.objects) {
    if (ob.class_name == "door") {
      EXPECT_EQ(pixel(ob.rect.center()), (Rgb{241, 180, 180})) << "door " << ob.id;
    }
  }
  EXPECT_EQ(pixel({4.225, 10.0}), (Rgb{0, 0, 0}));  // between Office 101 and Office 102
  // The legend's box 10 px right of the map (x 730), level with it; its first swatches (LegendStyle:
  // padding 8, rows 20, swatches 14, after the "Rooms" heading) in the four tints, in order.
  EXPECT_EQ(at_px(image, 730, 10), (Rgb{128, 128, 128}));
  EXPECT_EQ(at_px(image, 745, 48), kTint.at("office"));
  EXPECT_EQ(at_px(image, 745, 68), kTint.at("corridor"));
  EXPECT_EQ(at_px(image, 745, 88), kTint.at("kitchen"));
  EXPECT_EQ(at_px(image, 745, 108), kTint.at("meeting"));
}

}  // namespace
}  // namespace floorcue
