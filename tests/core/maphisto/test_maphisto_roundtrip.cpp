// Property: for random maps made only of what MAPhisto holds (pixel-aligned rectangles, rooms
// that tile the floor between walls), export -> import gives the same map back.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <set>

#include "core/map/maphisto.hpp"
#include "core/map/region_raster.hpp"
#include "tests/core/maphisto/maphisto_test_util.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

namespace fs = std::filesystem;

// The counter-clockwise outline of pixels [c1..c2] x [r1..r2].
Polygon pixel_box(const OccupancyGrid& g, int c1, int r1, int c2, int r2) {
  return {g.corner(c1, r2 + 1), g.corner(c2 + 1, r2 + 1), g.corner(c2 + 1, r1), g.corner(c1, r1)};
}

// A random level: a floor plan image on disk, rooms tiling a grid of cells with 1 px walls,
// objects on whole pixels (some on walls, some across two rooms, some past the image edge).
SemanticMap random_map(std::mt19937& rng, const fs::path& dir) {
  std::uniform_int_distribution<int> size_px(30, 90);
  const int w = size_px(rng), h = size_px(rng);
  const double resolutions[] = {0.05, 0.1, 0.025};
  const double res = resolutions[rng() % 3];
  std::uniform_real_distribution<double> origin(-50.0, 50.0);
  SemanticMap m;
  m.classes = default_classes();
  m.categories = default_categories();
  Level l;
  l.id = std::to_string(rng() % 5);
  l.floor_plan.params.resolution_m_per_px = res;
  l.floor_plan.params.origin_x_m = std::round(origin(rng) * 1e4) / 1e4;
  l.floor_plan.params.origin_y_m = std::round(origin(rng) * 1e5) / 1e5;
  cv::Mat img(h, w, CV_8UC1);
  cv::randu(img, 0, 2);
  img *= 254;  // free 254 / occupied 0
  const fs::path image = dir / "plan.png";
  EXPECT_TRUE(cv::imwrite(image.string(), img));
  l.floor_plan.image = image.string();
  l.floor_plan.grid = load_occupancy_grid(image, l.floor_plan.params);
  const OccupancyGrid& g = l.floor_plan.grid;
  const int nx = 1 + static_cast<int>(rng() % 3), ny = 1 + static_cast<int>(rng() % 3);
  int room_id = static_cast<int>(rng() % 4);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      Room r;
      r.id = room_id;
      room_id += 1 + static_cast<int>(rng() % 3);
      r.name = rng() % 3 == 0 ? "" : "R" + std::to_string(r.id);
      const size_t cat = rng() % (m.categories.size() + 1);
      r.category = cat == m.categories.size() ? "" : m.categories[cat];
      r.region = pixel_box(g, i * w / nx + 1, j * h / ny + 1, (i + 1) * w / nx - 1, (j + 1) * h / ny - 1);
      l.rooms.push_back(r);
    }
  }
  std::uniform_int_distribution<int> col(-2, w + 1), row(-2, h + 1);
  std::set<std::tuple<std::string, int, int, int, int>> used;  // one object per class and pixels
  std::set<int> ids;
  for (int k = 0, n = static_cast<int>(rng() % 30); k < n; ++k) {
    const int a = col(rng), b = std::min(a + static_cast<int>(rng() % 12), w + 1);
    const int c = row(rng), d = std::min(c + static_cast<int>(rng() % 12), h + 1);
    const std::string cls = m.classes[rng() % m.classes.size()].name;
    if (!used.emplace(cls, a, c, b, d).second) continue;
    int id = static_cast<int>(rng() % 10000);
    while (!ids.insert(id).second) ++id;
    l.objects.push_back({id, cls, maphisto_pixels_to_world({a, c, b, d}, g)});
  }
  m.levels.push_back(std::move(l));
  m.sort_elements();
  for (ObjectClass& c : m.classes) c.lidar_obstacle = rng() % 4 == 0;  // semantic.augmentedClasses
  return m;
}

TEST(MaphistoRoundTrip, RandomMapsComeBackUnchanged) {
  std::mt19937 rng(20240611);
  for (int trial = 0; trial < 40; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    test::TempDir src, out;
    const SemanticMap m = random_map(rng, src.path());
    (void)export_maphisto(m, 0, out.path());
    const MaphistoImport back = import_maphisto(out.path());
    // Rooms come back as exact pixel outlines: compare them as pixels, then everything else.
    const Level& l = m.levels[0];
    const Level& lb = back.map.levels[0];
    ASSERT_EQ(l.rooms.size(), lb.rooms.size());
    for (size_t r = 0; r < l.rooms.size(); ++r) {
      const cv::Mat want = rasterize_polygons({{1, l.rooms[r].region}}, l.floor_plan.grid);
      const cv::Mat got = rasterize_polygons({{1, lb.rooms[r].region}}, lb.floor_plan.grid);
      EXPECT_EQ(cv::countNonZero(want != got), 0) << "room " << l.rooms[r].id;
    }
    SemanticMap expected = m;
    for (size_t r = 0; r < l.rooms.size(); ++r) expected.levels[0].rooms[r].region = lb.rooms[r].region;
    test::expect_same_in_maphisto(expected, back.map);
    // Warnings only for the real defects such a random map has: objects reaching past the
    // image, and objects lying wholly between rooms (MAPhisto must list every object under
    // some room, so the export puts it in the nearest one and the import says so).
    for (const Diagnostic& d : back.warnings) {
      const bool known = d.message.find("reaches outside") != std::string::npos ||
                         d.message.find("but covers none of its roomseg pixels") != std::string::npos;
      EXPECT_TRUE(known) << d.message;
    }
  }
}

}  // namespace
}  // namespace floorcue
