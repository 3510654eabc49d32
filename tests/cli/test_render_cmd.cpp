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

TEST(RenderCommand, RendersTheDemoMapDeterministically) {
  test::TempDir tmp;
  const std::string demo = (test::source_dir() / "maps/demo-office/demo-office.floorcue.json").string();
  const auto a = test::run_floorcue("render '" + demo + "' -o '" + (tmp / "a.png").string() + "'");
  const auto b = test::run_floorcue("render '" + demo + "' -o '" + (tmp / "b.png").string() + "' --level 0");
  ASSERT_EQ(a.exit_code, 0) << a.err;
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
