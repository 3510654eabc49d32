#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "core/map/native_format.hpp"
#include "core/render/map_render.hpp"
#include "core/render/png.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

std::string tiny_path() { return (test::test_data_dir() / "render/tiny/tiny.floorcue.json").string(); }

TEST(RenderCommand, WritesAPngOfTheLevelAndPrintsItsPath) {
  test::TempDir tmp;
  const std::string out = (tmp / "tiny.png").string();
  const auto r = test::run_floorcue("render '" + tiny_path() + "' -o '" + out + "' --scale 3 --no-legend");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, out + "\n");
  const cv::Mat image = cv::imread(out, cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  // The CLI draws what the library draws with the same options.
  const SemanticMap map = load_semantic_map(tiny_path());
  RenderOptions o;
  o.scale = 3;
  o.legend = false;
  const cv::Mat expected = render_map(map, map.levels[0], o);
  ASSERT_EQ(image.size(), expected.size());
  EXPECT_EQ(cv::norm(image, expected, cv::NORM_INF), 0.0);
  EXPECT_GE(image.cols, 8 * 3);
  EXPECT_GE(image.rows, 6 * 3);
  // With the legend the picture is wider, the map area the same.
  const auto with_legend = test::run_floorcue("render '" + tiny_path() + "' -o '" + out + "' --scale 3");
  ASSERT_EQ(with_legend.exit_code, 0) << with_legend.err;
  EXPECT_GT(cv::imread(out, cv::IMREAD_COLOR).cols, image.cols);
}

Rgb at(const cv::Mat& image, int x, int y) {
  const cv::Vec3b v = image.at<cv::Vec3b>(y, x);
  return {v[2], v[1], v[0]};
}

// The demo map as `floorcue render` draws it by default (scale 2: 40 px per metre), checked at
// pixels computed by hand from maps/demo-office/demo-office.floorcue.json (355 x 272 cells of
// 0.05 m, origin (-0.5, -0.5)). The title's height is the font's, so the map's top row is found
// from the grey frame around it, in the column just right of the map (x 10 + 710), which the
// title (about 200 px wide) does not reach.
TEST(RenderCommand, DrawsTheDemoMapsRoomsDoorsLegendAndScaleBar) {
  test::TempDir tmp;
  const std::string demo = (test::source_dir() / "maps/demo-office/demo-office.floorcue.json").string();
  const auto a = test::run_floorcue("render '" + demo + "' -o '" + (tmp / "a.png").string() + "'");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const cv::Mat image = cv::imread((tmp / "a.png").string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  ASSERT_GT(image.cols, 10 + 710 + 10);
  int top = -1;  // the map's first row
  for (int y = 0; y < image.rows && top < 0; ++y) {
    if (at(image, 720, y) == (Rgb{128, 128, 128})) top = y + 1;
  }
  ASSERT_GT(top, 10);  // below the title
  ASSERT_GT(image.rows, top + 544 + 10);
  EXPECT_EQ(at(image, 720, top + 544), (Rgb{128, 128, 128}));  // the frame's last row
  EXPECT_EQ(at(image, 9, top + 100), (Rgb{128, 128, 128}));    // and its left column
  // World (x, y) m -> pixel (10 + 40 (x + 0.5), top + 544 - 40 (y + 0.5)).
  const auto pixel = [&](double x, double y) {
    return at(image, 10 + static_cast<int>(40 * (x + 0.5)), top + static_cast<int>(544 - 40 * (y + 0.5)));
  };
  // Room tints (alpha 77 over white) of office, corridor, kitchen and meeting room, at points of
  // free space away from objects and labels; a wall; a door's fill, (214, 39, 40) at alpha 89.
  EXPECT_EQ(pixel(1.0, 8.5), (Rgb{198, 222, 238}));    // Office 101
  EXPECT_EQ(pixel(4.0, 6.3), (Rgb{255, 232, 201}));    // Corridor
  EXPECT_EQ(pixel(11.5, 8.2), (Rgb{198, 230, 206}));   // Kitchen
  EXPECT_EQ(pixel(5.0, 4.3), (Rgb{245, 194, 224}));    // Meeting room
  EXPECT_EQ(pixel(4.225, 10.0), (Rgb{0, 0, 0}));       // the wall between Office 101 and 102
  EXPECT_EQ(pixel(1.1, 7.375), (Rgb{241, 180, 180}));  // door 1
  // The legend 10 px right of the map, level with its top; its first swatch the office tint.
  EXPECT_EQ(at(image, 730, top), (Rgb{128, 128, 128}));
  EXPECT_EQ(at(image, 745, top + 38), (Rgb{198, 222, 238}));
  // The scale bar, 10 px below the map after 5 px ticks: the longest round length up to a third
  // of the map's width (236 px) is 5 m = 200 px, black from x 10 to 209.
  const int bar_row = top + 544 + 10 + 5 + 2;
  EXPECT_EQ(at(image, 10, bar_row), (Rgb{0, 0, 0}));
  EXPECT_EQ(at(image, 209, bar_row), (Rgb{0, 0, 0}));
  EXPECT_EQ(at(image, 210, bar_row), (Rgb{255, 255, 255}));
  // --level 0 picks the same level as no --level.
  const auto b = test::run_floorcue("render '" + demo + "' -o '" + (tmp / "b.png").string() + "' --level 0");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(test::read_text(tmp / "a.png"), test::read_text(tmp / "b.png"));
}

TEST(RenderCommand, RefusesToWriteOverTheMapsFloorPlanImage) {
  // docs/cad-import.md once rendered office.floorcue.json to office.png, its own floor plan.
  test::TempDir tmp;
  std::filesystem::copy(test::test_data_dir() / "render" / "tiny", tmp.path() / "tiny");
  const SemanticMap map = load_semantic_map(tmp / "tiny/tiny.floorcue.json");
  const std::filesystem::path image = tmp.path() / "tiny" / map.levels[0].floor_plan.image;
  const std::string before = test::read_text(image);
  const auto r = test::run_floorcue("render " + test::shell_quote(tmp / "tiny/tiny.floorcue.json") + " -o " +
                                    test::shell_quote(image));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("is the map's floor plan image"), std::string::npos) << r.err;
  EXPECT_EQ(test::read_text(image), before);
}

TEST(RenderCommand, BadArgumentsExitTwoWithOneLineNamingTheProblem) {
  test::TempDir tmp;
  const std::string out = (tmp / "x.png").string();
  auto r = test::run_floorcue("render '" + tiny_path() + "' -o '" + out + "' --level 9");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no level '9' (levels: 0)"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  r = test::run_floorcue("render '" + tiny_path() + "' -o '" + out + "' --scale 0");
  EXPECT_EQ(r.exit_code, 2);
  r = test::run_floorcue("render '" + tiny_path() + "' -o '" + (tmp / "no/such/dir/x.png").string() + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no/such/dir"), std::string::npos) << r.err;
  r = test::run_floorcue("render '" + (tmp / "missing.floorcue.json").string() + "' -o '" + out + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.floorcue.json"), std::string::npos) << r.err;
  r = test::run_floorcue("render --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--no-legend"), std::string::npos);
}

}  // namespace
}  // namespace floorcue
