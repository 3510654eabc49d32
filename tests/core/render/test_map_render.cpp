#include "core/render/map_render.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "core/common/error.hpp"
#include "core/map/native_format.hpp"
#include "core/render/png.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

SemanticMap tiny_map() { return load_semantic_map(test::test_data_dir() / "render/tiny/tiny.floorcue.json"); }

// Only the map: margins are then 10 px (scale 2) on every side, and floor-plan cell (u, v)
// covers image pixels [10 + 2u, 12 + 2u) x [10 + 2v, 12 + 2v).
RenderOptions bare(int scale = 2) {
  RenderOptions o;
  o.scale = scale;
  o.legend = false;
  o.scale_bar = false;
  o.title = false;
  o.room_labels = false;
  return o;
}

Rgb at(const cv::Mat& image, int x, int y) {
  const cv::Vec3b v = image.at<cv::Vec3b>(y, x);
  return {v[2], v[1], v[0]};
}

// Longest run of black pixels in a row.
int longest_black_run(const cv::Mat& image, int y) {
  int best = 0;
  int run = 0;
  for (int x = 0; x < image.cols; ++x) {
    run = at(image, x, y) == Rgb{0, 0, 0} ? run + 1 : 0;
    best = std::max(best, run);
  }
  return best;
}

TEST(RenderMap, PaintsHandComputedColoursAtHandComputedPixels) {
  const SemanticMap map = tiny_map();
  const cv::Mat image = render_map(map, map.levels[0], bare());
  ASSERT_EQ(image.cols, 8 * 2 + 20);
  ASSERT_EQ(image.rows, 6 * 2 + 20);
  EXPECT_EQ(at(image, 2, 2), (Rgb{255, 255, 255}));  // margin
  EXPECT_EQ(at(image, 9, 9), (Rgb{128, 128, 128}));  // frame around the map
  EXPECT_EQ(at(image, 10, 10), (Rgb{0, 0, 0}));      // wall, cell (0, 0)
  EXPECT_EQ(at(image, 25, 19), (Rgb{0, 0, 0}));      // wall, cell (7, 4)
  // Room A (office: palette 0 = (66, 146, 198)) at alpha round(0.3 * 255) = 77 over white, cell
  // (1, 1): r = (66 * 77 + 255 * 178 + 127) / 255 = 198, g = 222, b = 238.
  EXPECT_EQ(at(image, 12, 12), (Rgb{198, 222, 238}));
  // Room B (kitchen: palette 2 = (65, 171, 93)), cell (4, 1): (198, 230, 206).
  EXPECT_EQ(at(image, 18, 12), (Rgb{198, 230, 206}));
  // Cell (6, 4) is unknown: grey, even though room B's polygon covers it.
  EXPECT_EQ(at(image, 22, 18), (Rgb{200, 200, 200}));
  // The sink, cells (5..6, 2..3) = pixels x 20..23, y 14..17: a 1 px outline in its colour
  // (31, 119, 180), inside it the colour at alpha round(0.35 * 255) = 89 over room B's tint:
  // r = (31 * 89 + 198 * 166 + 127) / 255 = 140, g = (119 * 89 + 230 * 166 + 127) / 255 = 191,
  // b = (180 * 89 + 206 * 166 + 127) / 255 = 197.
  EXPECT_EQ(at(image, 20, 14), (Rgb{31, 119, 180}));
  EXPECT_EQ(at(image, 23, 17), (Rgb{31, 119, 180}));
  EXPECT_EQ(at(image, 21, 15), (Rgb{140, 191, 197}));
  EXPECT_EQ(at(image, 22, 16), (Rgb{140, 191, 197}));
  EXPECT_EQ(at(image, 19, 15), (Rgb{198, 230, 206}));  // just left of the sink: room B again
}

TEST(RenderMap, LidarObstaclesGetAThickOutlineAndALegendNote) {
  SemanticMap map = tiny_map();
  map.classes[0].lidar_obstacle = true;
  const cv::Mat image = render_map(map, map.levels[0], bare());
  // The sink's 4 x 4 pixels (x 20..23, y 14..17) with a 3 px outline: no blended inside left.
  EXPECT_EQ(at(image, 20, 14), (Rgb{31, 119, 180}));
  EXPECT_EQ(at(image, 21, 15), (Rgb{31, 119, 180}));  // (140, 191, 197) with a 1 px outline
  EXPECT_EQ(at(image, 22, 16), (Rgb{31, 119, 180}));
  EXPECT_EQ(at(image, 19, 15), (Rgb{198, 230, 206}));  // outside: unchanged
  const Legend legend = map_legend(map, map.levels[0]);
  ASSERT_EQ(legend.sections.back().title, "Objects");
  EXPECT_EQ(legend.sections.back().entries.at(0).label, "sink (1, LiDAR obstacle: thick outline)");
  map.classes[0].lidar_obstacle = false;
  EXPECT_EQ(map_legend(map, map.levels[0]).sections.back().entries.at(0).label, "sink (1)");
}

TEST(RenderMap, ScaleBarIsTheRoundLengthAtTheMapsPixelsPerMetre) {
  const SemanticMap map = tiny_map();
  RenderOptions o = bare();
  o.scale_bar = true;
  // 0.5 m/px at scale 2 = 4 px/m; the bar may be up to max(40, 16 / 3) = 40 px: 10 m = 40 px.
  cv::Mat image = render_map(map, map.levels[0], o);
  // The bar's rows: below the map (y 10..21), 10 px padding, 5 px ticks, then 5 bar rows: 37..41.
  EXPECT_EQ(longest_black_run(image, 39), 40);
  EXPECT_EQ(at(image, 10, 39), (Rgb{0, 0, 0}));
  EXPECT_EQ(at(image, 49, 39), (Rgb{0, 0, 0}));
  // Scale 5: 10 px/m, up to 40 px: 2 m = 20 px (5 m = 50 px is too long).
  o.scale = 5;
  image = render_map(map, map.levels[0], o);
  const int ui_pad = 25;                                 // pad 10 px x max(1, 5 / 2)
  const int bar_row = ui_pad + 6 * 5 + ui_pad + 13 + 6;  // ticks 12.5 -> 13 px, then the bar's middle
  EXPECT_EQ(longest_black_run(image, bar_row), 20);
}

// True when some pixel of the box is dark (text is drawn in black).
bool has_ink(const cv::Mat& image, const cv::Rect& box) {
  for (int y = box.y; y < box.y + box.height; ++y) {
    for (int x = box.x; x < box.x + box.width; ++x) {
      const Rgb c = at(image, x, y);
      if (c.r < 100 && c.g < 100 && c.b < 100) return true;
    }
  }
  return false;
}

TEST(RenderMap, LegendSwatchesShowTheMapsColoursAtHandComputedPixels) {
  // The picture as the PNG bytes hold it, read back with OpenCV's own decoder.
  const SemanticMap map = tiny_map();
  RenderOptions o = bare();
  o.legend = true;
  const std::string png = encode_png(render_map(map, map.levels[0], o));
  const cv::Mat image = cv::imdecode(std::vector<uchar>(png.begin(), png.end()), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  // The map (16 x 12 px at (10, 10)) is where it is without the legend.
  EXPECT_EQ(at(image, 10, 10), (Rgb{0, 0, 0}));
  EXPECT_EQ(at(image, 12, 12), (Rgb{198, 222, 238}));
  // The legend box (LegendStyle at scale 2: padding 8, rows 20, swatches 14, gap 6) is 10 px
  // right of the map, level with its top: x0 = 10 + 16 + 10 = 36, y0 = 10, grey border. It is
  // 8 + 20 ("Rooms") + 2 x 20 + 6 + 20 ("Objects") + 20 + 8 = 122 px tall; the canvas grows
  // below the map to hold it and a 10 px margin: 10 + 12 + max(10, 122 + 10 - 12) = 142 rows.
  ASSERT_EQ(image.rows, 142);
  EXPECT_EQ(at(image, 36, 10), (Rgb{128, 128, 128}));
  EXPECT_EQ(at(image, 36, 131), (Rgb{128, 128, 128}));
  EXPECT_EQ(at(image, 37, 11), (Rgb{255, 255, 255}));
  EXPECT_EQ(at(image, 36, 132), (Rgb{255, 255, 255}));
  // Swatches at x 44..57; a room's row k (0, 1) starts at y0 + 8 + 20 + 20 k, its swatch 3 px
  // lower, grey-edged, filled with the tint as on the map: office (198, 222, 238) first,
  // kitchen (198, 230, 206) second (the map's category order).
  EXPECT_EQ(at(image, 44, 41), (Rgb{160, 160, 160}));
  EXPECT_EQ(at(image, 51, 48), (Rgb{198, 222, 238}));
  EXPECT_EQ(at(image, 51, 68), (Rgb{198, 230, 206}));
  // The objects' section after a 6 px gap and its heading: row y 104, swatch y 107..120 with a
  // 2 px outline in the sink's colour and the fill at alpha 89 over white:
  // ((31, 119, 180) * 89 + 255 * 166 + 127) / 255 = (177, 208, 229).
  EXPECT_EQ(at(image, 44, 107), (Rgb{31, 119, 180}));
  EXPECT_EQ(at(image, 45, 108), (Rgb{31, 119, 180}));
  EXPECT_EQ(at(image, 51, 114), (Rgb{177, 208, 229}));
  // Each row has its label right of the swatch (x from 44 + 14 + 6 = 64), and the headings are
  // above the swatches; the swatch column holds no text.
  EXPECT_TRUE(has_ink(image, {64, 38, image.cols - 64, 20}));   // office (1)
  EXPECT_TRUE(has_ink(image, {64, 58, image.cols - 64, 20}));   // kitchen (1)
  EXPECT_TRUE(has_ink(image, {64, 104, image.cols - 64, 20}));  // sink (1)
  EXPECT_TRUE(has_ink(image, {44, 18, 40, 20}));                // Rooms
  EXPECT_TRUE(has_ink(image, {44, 84, 40, 20}));                // Objects
  EXPECT_FALSE(has_ink(image, {44, 41, 14, 14}));
}

TEST(RenderMap, ElementOrderDoesNotChangeThePicture) {
  const SemanticMap map =
      load_semantic_map(test::source_dir() / "maps/demo-office/demo-office.floorcue.json");
  SemanticMap shuffled = map;
  std::mt19937 rng(7);
  std::shuffle(shuffled.levels[0].objects.begin(), shuffled.levels[0].objects.end(), rng);
  std::shuffle(shuffled.levels[0].rooms.begin(), shuffled.levels[0].rooms.end(), rng);
  EXPECT_EQ(encode_png(render_map(map, map.levels[0])), encode_png(render_map(shuffled, shuffled.levels[0])));
}

TEST(RenderMap, LegendAndTitleWidenTheCanvasButKeepTheMapPixels) {
  const SemanticMap map = tiny_map();
  const cv::Mat plain = render_map(map, map.levels[0], bare());
  RenderOptions o = bare();
  o.legend = true;
  o.title = true;
  const Legend legend = map_legend(map, map.levels[0], o);
  ASSERT_EQ(legend.sections.size(), 2u);
  EXPECT_EQ(legend.sections[0].entries[0].label, "office (1)");
  EXPECT_EQ(legend.sections[0].entries[1].label, "kitchen (1)");
  EXPECT_EQ(legend.sections[1].entries[0].label, "sink (1)");
  const Canvas canvas = make_map_canvas(map.levels[0], o, legend, default_title(map, map.levels[0]));
  const cv::Rect area = canvas.map_area_px();
  EXPECT_EQ(area.size(), cv::Size(16, 12));
  EXPECT_GT(canvas.width_px(), plain.cols + legend_size(legend).width);
  EXPECT_GT(area.y, 10);
  const cv::Mat full = render_map(map, map.levels[0], o);
  EXPECT_EQ(full.cols, canvas.width_px());
  // The floor plan lands at the map area: a wall there, a room tint one cell in.
  EXPECT_EQ(at(full, area.x, area.y), (Rgb{0, 0, 0}));
  EXPECT_EQ(at(full, area.x + 2, area.y + 2), (Rgb{198, 222, 238}));
}

TEST(RenderMap, DefaultTitleNamesMapAndLevel) {
  SemanticMap map = tiny_map();
  EXPECT_EQ(default_title(map, map.levels[0]), "tiny - level 0");
  map.levels[0].name = "Ground";
  map.name.clear();
  EXPECT_EQ(default_title(map, map.levels[0]), "tiny - level 0 (Ground)");  // from the file name
}

TEST(RenderMap, UnknownCategoriesAndClassesAreListedAsUnlisted) {
  SemanticMap map = tiny_map();
  map.levels[0].rooms[0].category = "lab";
  map.levels[0].rooms[1].category = "";
  map.levels[0].objects.push_back({2, "robot", {0.0, 3.0, 0.5, 3.5}});
  const Legend legend = map_legend(map, map.levels[0]);
  EXPECT_EQ(legend.sections[0].entries[0].label, "lab (1, unlisted)");
  EXPECT_EQ(legend.sections[0].entries[1].label, "(no category) (1)");
  EXPECT_EQ(legend.sections[1].entries[1].label, "robot (1, unlisted)");
  EXPECT_NO_THROW((void)render_map(map, map.levels[0]));
}

TEST(RenderMap, BadInputIsAClearError) {
  SemanticMap map = tiny_map();
  RenderOptions o;
  o.scale = 0;
  EXPECT_THROW((void)render_map(map, map.levels[0], o), Error);
  o.scale = kMaxRenderScale + 1;
  EXPECT_THROW((void)render_map(map, map.levels[0], o), Error);
  try {
    (void)find_level(map, "7");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no level '7' (levels: 0)"), std::string::npos) << e.what();
  }
  EXPECT_EQ(&find_level(map, ""), &map.levels[0]);
  map.levels[0].floor_plan.grid = OccupancyGrid();
  EXPECT_THROW((void)render_map(map, map.levels[0]), Error);
}

TEST(LabelPoint, IsTheCentroidOrInsideTheWidestSpan) {
  const Polygon square{{0.0, 0.0}, {2.0, 0.0}, {2.0, 2.0}, {0.0, 2.0}};
  EXPECT_TRUE(label_point(square).isApprox(Point2(1.0, 1.0)));
  // A U shape: the centroid (x = 3) falls in the notch; the label goes into a wider arm.
  const Polygon u{{0.0, 0.0}, {6.0, 0.0}, {6.0, 4.0}, {5.0, 4.0},
                  {5.0, 1.0}, {1.0, 1.0}, {1.0, 4.0}, {0.0, 4.0}};
  const Point2 p = label_point(u);
  EXPECT_TRUE(contains(u, p)) << p.transpose();
}

}  // namespace
}  // namespace floorcue
