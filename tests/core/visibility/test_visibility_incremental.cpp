// Incremental updates after object edits must equal full rebuilds (issue: random seeded edit
// sequences).

#include <random>

#include <gtest/gtest.h>

#include "core/map/maphisto.hpp"
#include "core/visibility/visibility_map.hpp"
#include "tests/core/visibility/synthetic_building.hpp"
#include "tests/core/visibility/visibility_test_util.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue::test {
namespace {

// One random edit of the objects of level 0: add, move, resize, delete or change class. Classes
// are drawn from the map's (dynamic ones included) plus one the map does not list.
std::string random_edit(SemanticMap& map, std::mt19937_64& rng) {
  std::vector<Object>& objects = map.levels[0].objects;
  const OccupancyGrid& g = map.levels[0].floor_plan.grid;
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto any_class = [&]() -> std::string {
    const size_t i = rng() % (map.classes.size() + 1);
    return i == map.classes.size() ? "gizmo" : map.classes[i].name;
  };
  const int kind = objects.empty() ? 0 : static_cast<int>(rng() % 5);
  const size_t victim = objects.empty() ? 0 : rng() % objects.size();
  const Rect b = g.bounds();
  switch (kind) {
    case 0: {
      const double x = uniform(b.x_min_m - 0.5, b.x_max_m);
      const double y = uniform(b.y_min_m - 0.5, b.y_max_m);
      objects.push_back({map.next_object_id(), any_class(), {x, y, x + uniform(0.0, 1.5), y + uniform(0.0, 1.0)}});
      return "add";
    }
    case 1: {
      const double dx = uniform(-2, 2) * (rng() % 4 == 0 ? 0.01 : 1.0);  // sometimes within a cell
      const double dy = uniform(-2, 2) * (rng() % 4 == 0 ? 0.01 : 1.0);
      Rect& r = objects[victim].rect;
      r = {r.x_min_m + dx, r.y_min_m + dy, r.x_max_m + dx, r.y_max_m + dy};
      return "move";
    }
    case 2: {
      Rect& r = objects[victim].rect;
      r.x_max_m += uniform(-0.8, 0.8);  // may invert the rectangle
      r.y_min_m += uniform(-0.5, 0.5);
      return "resize";
    }
    case 3:
      objects.erase(objects.begin() + static_cast<ptrdiff_t>(victim));
      return "delete";
    default:
      objects[victim].class_name = any_class();
      return "class";
  }
}

void run_random_edits(SemanticMap map, const VisibilityConfig& config, uint64_t seed, int steps) {
  VisibilityMap vis = VisibilityMap::build(map, 0, config);
  std::mt19937_64 rng(seed);
  int incremental = 0;
  for (int step = 0; step < steps; ++step) {
    const std::string edit = random_edit(map, rng);
    const VisibilityMap::Update how = vis.update(map, 0, config.threads);
    ASSERT_NE(how, VisibilityMap::Update::kRebuilt) << "step " << step << " (" << edit << ")";
    incremental += how == VisibilityMap::Update::kIncremental ? 1 : 0;
    ASSERT_EQ(vis, VisibilityMap::build(map, 0, config)) << "step " << step << " (" << edit << ")";
  }
  EXPECT_GT(incremental, steps / 2);
}

TEST(VisibilityIncremental, RandomEditSequencesEqualFullRebuilds) {
  const SemanticMap map = synthetic_building({.width_px = 240, .height_px = 200, .objects = 50, .seed = 21});
  run_random_edits(map, {}, 1234, 60);
}

TEST(VisibilityIncremental, RandomEditsWithManyBinsAndRangeEqualFullRebuilds) {
  const SemanticMap map = synthetic_building({.width_px = 200, .height_px = 180, .objects = 40, .seed = 8});
  run_random_edits(map, {.bins = 72, .max_range_m = 2.5, .threads = 2}, 99, 40);
  run_random_edits(map, {.bins = 128, .threads = 1}, 7, 20);
}

TEST(VisibilityIncremental, UnchangedGridOrClassesChangesSayWhatHappened) {
  SemanticMap map = synthetic_building({.width_px = 160, .height_px = 140, .objects = 20, .seed = 2});
  VisibilityMap vis = VisibilityMap::build(map, 0, {});
  EXPECT_EQ(vis.update(map, 0), VisibilityMap::Update::kUnchanged);
  map.levels[0].floor_plan.grid.set_value(50, 50, 100);
  EXPECT_EQ(vis.update(map, 0), VisibilityMap::Update::kRebuilt);
  EXPECT_EQ(vis, VisibilityMap::build(map, 0, {}));
  map.classes[map.class_index("chair")].dynamic = false;
  EXPECT_EQ(vis.update(map, 0), VisibilityMap::Update::kRebuilt);
  EXPECT_EQ(vis, VisibilityMap::build(map, 0, {}));
}

TEST(VisibilityIncremental, JMapSingleObjectEditsEqualFullRebuilds) {
  FLOORCUE_REQUIRE_SHARED_DATA("hsmcl-jmap");
  SemanticMap map = import_maphisto(shared_data_dir() / "hsmcl-jmap").map;
  VisibilityMap vis = VisibilityMap::build(map, 0, {});
  std::mt19937_64 rng(5);
  for (int step = 0; step < 6; ++step) {
    const std::string edit = random_edit(map, rng);
    EXPECT_NE(vis.update(map, 0), VisibilityMap::Update::kRebuilt);
    ASSERT_EQ(vis, VisibilityMap::build(map, 0, {})) << "step " << step << " (" << edit << ")";
  }
}

}  // namespace
}  // namespace floorcue::test
