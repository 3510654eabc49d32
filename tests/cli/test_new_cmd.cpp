#include <filesystem>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/map/native_format.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

namespace fs = std::filesystem;

// tests/data/rooms/small-office: a corridor and five rooms behind 0.9 m doors (see
// make_small_office.py), 240 x 160 px at 0.05 m/px, origin (-1, 2).
fs::path small_office() { return test::test_data_dir() / "rooms" / "small-office"; }

using test::shell_quote;

TEST(NewCommand, FromYamlWritesAMapWithSegmentedRoomsAndDefaultClasses) {
  test::TempDir tmp;
  const fs::path out = tmp / "maps" / "office.floorcue.json";
  fs::create_directories(out.parent_path());
  const auto r = test::run_floorcue("new " + shell_quote(small_office() / "small-office.yaml") + " -o " +
                                    shell_quote(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const SemanticMap map = load_semantic_map(out);
  EXPECT_EQ(map.name, "office");
  EXPECT_EQ(map.classes, default_classes());
  EXPECT_EQ(map.categories, default_categories());
  ASSERT_EQ(map.levels.size(), 1u);
  const Level& level = map.levels[0];
  EXPECT_EQ(level.rooms.size(), 6u);
  EXPECT_TRUE(level.objects.empty());
  EXPECT_EQ(level.floor_plan.grid.width_px(), 240);
  EXPECT_DOUBLE_EQ(level.floor_plan.params.origin_x_m, -1.0);
  // Referenced relative to the output's folder, not copied.
  EXPECT_EQ(level.floor_plan.image,
            fs::relative(small_office() / "small-office.pgm", out.parent_path()).generic_string());
  EXPECT_FALSE(fs::exists(out.parent_path() / "small-office.pgm"));
  for (const Room& room : level.rooms) {
    EXPECT_TRUE(room.name.empty());
    EXPECT_TRUE(room.category.empty());
    EXPECT_GT(signed_area(room.region), 4.0) << "room " << room.id;
  }
}

TEST(NewCommand, FromImageUsesResolutionAndOrigin) {
  test::TempDir tmp;
  const fs::path out = tmp / "plain.floorcue.json";
  const auto r = test::run_floorcue("new " + shell_quote(small_office() / "small-office.pgm") +
                                    " --resolution 0.125 --origin=-3.5,4 -o " + shell_quote(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const SemanticMap map = load_semantic_map(out);
  const FloorPlan& fp = map.levels[0].floor_plan;
  EXPECT_DOUBLE_EQ(fp.params.resolution_m_per_px, 0.125);
  EXPECT_DOUBLE_EQ(fp.params.origin_x_m, -3.5);
  EXPECT_DOUBLE_EQ(fp.params.origin_y_m, 4.0);
  // At 0.125 m/px the 18 px doors are 2.25 m wide, wider than the default door width (1.7 m),
  // but the rooms are more than the widening (1.7 m) wider than them: still six rooms.
  ASSERT_EQ(map.levels[0].rooms.size(), 6u);
  for (const Room& room : map.levels[0].rooms) {
    const Rect box = bounding_box(room.region);
    EXPECT_GE(box.x_min_m, -3.5);
    EXPECT_LE(box.x_max_m, -3.5 + 240 * 0.125);
  }
}

// A plan drawn on grey 205, map_saver's unknown: three 4 x 4 m white rooms behind 0.9 m doors,
// black walls, and 66 % of the image grey around them.
TEST(NewCommand, SaysHowMuchOfAGreyPlanIsUnknownAndSegmentsItsFreeSpace) {
  test::TempDir tmp;
  cv::Mat img(200, 300, CV_8UC1, cv::Scalar(205));
  cv::rectangle(img, {20, 40}, {266, 122}, cv::Scalar(0), cv::FILLED);
  for (int k = 0; k < 3; ++k)
    cv::rectangle(img, {21 + 82 * k, 41}, {100 + 82 * k, 120}, cv::Scalar(255), cv::FILLED);
  for (int k = 1; k < 3; ++k)
    cv::rectangle(img, {19 + 82 * k, 60}, {20 + 82 * k, 77}, cv::Scalar(255), cv::FILLED);
  ASSERT_TRUE(cv::imwrite((tmp / "grey.png").string(), img));
  const auto r = test::run_floorcue("new " + shell_quote(tmp / "grey.png") + " --resolution 0.05 -o " +
                                    shell_quote(tmp / "grey.floorcue.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(load_semantic_map(tmp / "grey.floorcue.json").levels[0].rooms.size(), 3u);
  EXPECT_NE(r.err.find("warning: " + (tmp / "grey.png").string() + ": 66 % of the floor plan is unknown"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("only the free space (32 %, 48 m2) was segmented, into 3 rooms"), std::string::npos)
      << r.err;
}

TEST(NewCommand, DoorWidthOptionReachesTheSegmentation) {
  test::TempDir tmp;
  const auto r =
      test::run_floorcue("new " + shell_quote(small_office() / "small-office.yaml") +
                         " --door-width 0.5 --widening 0 -o " + shell_quote(tmp / "a.floorcue.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(load_semantic_map(tmp / "a.floorcue.json").levels[0].rooms.size(), 1u);  // doors stay open
  EXPECT_NE(r.err.find("became one room"), std::string::npos) << r.err;              // and it says so
}

TEST(NewCommand, BareImageWithoutResolutionIsAnError) {
  test::TempDir tmp;
  const auto r = test::run_floorcue("new " + shell_quote(small_office() / "small-office.pgm") + " -o " +
                                    shell_quote(tmp / "x.floorcue.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--resolution"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("small-office.pgm"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "x.floorcue.json"));
}

TEST(NewCommand, YamlWithoutResolutionIsAnError) {
  test::TempDir tmp;
  fs::copy_file(small_office() / "small-office.pgm", tmp / "plan.pgm");
  test::write_text(tmp / "plan.yaml", "image: plan.pgm\norigin: [0, 0, 0]\nnegate: 0\n");
  const auto r = test::run_floorcue("new " + shell_quote(tmp / "plan.yaml") + " -o " +
                                    shell_quote(tmp / "x.floorcue.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("plan.yaml"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("resolution"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "x.floorcue.json"));
}

TEST(NewCommand, MissingImageIsAnError) {
  test::TempDir tmp;
  test::write_text(tmp / "plan.yaml", "image: gone.png\nresolution: 0.05\norigin: [0, 0, 0]\n");
  auto r = test::run_floorcue("new " + shell_quote(tmp / "plan.yaml") + " -o " +
                              shell_quote(tmp / "x.floorcue.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("gone.png"), std::string::npos) << r.err;
  r = test::run_floorcue("new " + shell_quote(tmp / "nothing.png") + " --resolution 0.05 -o " +
                         shell_quote(tmp / "x.floorcue.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("nothing.png"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp / "x.floorcue.json"));
}

TEST(NewCommand, RefusesToReplaceAFileUnlessForced) {
  test::TempDir tmp;
  test::write_text(tmp / "x.floorcue.json", "precious");
  const std::string args = "new " + shell_quote(small_office() / "small-office.yaml") + " -o " +
                           shell_quote(tmp / "x.floorcue.json");
  auto r = test::run_floorcue(args);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(test::read_text(tmp / "x.floorcue.json"), "precious");
  r = test::run_floorcue(args + " --force");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(load_semantic_map(tmp / "x.floorcue.json").levels[0].rooms.size(), 6u);
}

TEST(NewCommand, HelpDescribesBothForms) {
  const auto r = test::run_floorcue("new --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--resolution"), std::string::npos);
  EXPECT_NE(r.out.find("--door-width"), std::string::npos);
}

}  // namespace
}  // namespace floorcue
