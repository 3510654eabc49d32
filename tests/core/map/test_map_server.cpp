#include "core/map/map_server.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "core/common/error.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

using test::TempDir;
using test::write_text;

// One row of grey shades: 0 (black), 64, 128, 200, 254, 255 (white).
// occ = 1 - shade/255: 1.0, 0.749, 0.498, 0.216, 0.0039, 0.0.
cv::Mat shades_row() {
  cv::Mat img(1, 6, CV_8UC1);
  const uint8_t v[] = {0, 64, 128, 200, 254, 255};
  for (int i = 0; i < 6; ++i) img.at<uint8_t>(0, i) = v[i];
  return img;
}

std::vector<int> row_values(const OccupancyGrid& g) {
  std::vector<int> out;
  for (int c = 0; c < g.width_px(); ++c) out.push_back(g.value(c, 0));
  return out;
}

TEST(MapServer, TrinaryThresholdsAsNav2) {
  TempDir dir;
  cv::imwrite((dir / "m.png").string(), shades_row());
  MapServerParams p;  // occupied 0.65, free 0.196
  const OccupancyGrid g = load_occupancy_grid(dir / "m.png", p);
  // 1.0 > .65 -> 100; .749 -> 100; .498 unknown; .216 unknown (not < .196); .0039 free; 0 free.
  EXPECT_EQ(row_values(g), (std::vector<int>{100, 100, -1, -1, 0, 0}));
}

TEST(MapServer, NegateSwapsFreeAndOccupied) {
  TempDir dir;
  cv::imwrite((dir / "m.png").string(), shades_row());
  MapServerParams p;
  p.negate = true;  // occ = shade: 0, .251, .502, .784, .996, 1
  const OccupancyGrid g = load_occupancy_grid(dir / "m.png", p);
  EXPECT_EQ(row_values(g), (std::vector<int>{0, -1, -1, 100, 100, 100}));
}

TEST(MapServer, ScaleModeIsLinearBetweenThresholds) {
  TempDir dir;
  cv::imwrite((dir / "m.png").string(), shades_row());
  MapServerParams p;
  p.mode = MapMode::kScale;
  const OccupancyGrid g = load_occupancy_grid(dir / "m.png", p);
  // .498: rint((.498 - .196) / (.65 - .196) * 100) = rint(66.57) = 67; .216: rint(4.43) = 4.
  EXPECT_EQ(row_values(g), (std::vector<int>{100, 100, 67, 4, 0, 0}));
}

TEST(MapServer, ScaleModeTreatsTransparentPixelsAsUnknown) {
  TempDir dir;
  cv::Mat img(1, 2, CV_8UC4, cv::Scalar(255, 255, 255, 255));
  img.at<cv::Vec4b>(0, 1) = {255, 255, 255, 128};
  cv::imwrite((dir / "m.png").string(), img);
  MapServerParams p;
  p.mode = MapMode::kScale;
  EXPECT_EQ(row_values(load_occupancy_grid(dir / "m.png", p)), (std::vector<int>{0, -1}));
  // Trinary averages opacity in: white with alpha 128 -> shade (3 + 0.502) / 4 = .875, occ .125 -> free.
  p.mode = MapMode::kTrinary;
  EXPECT_EQ(row_values(load_occupancy_grid(dir / "m.png", p)), (std::vector<int>{0, 0}));
}

TEST(MapServer, RawModeKeepsValuesUpTo100) {
  TempDir dir;
  cv::imwrite((dir / "m.png").string(), shades_row());
  MapServerParams p;
  p.mode = MapMode::kRaw;
  EXPECT_EQ(row_values(load_occupancy_grid(dir / "m.png", p)), (std::vector<int>{0, 64, -1, -1, -1, -1}));
}

TEST(MapServer, ColourShadeIsTheMeanOfChannels) {
  TempDir dir;
  cv::Mat img(1, 1, CV_8UC3, cv::Scalar(255, 255, 0));  // mean 170 -> occ .333: unknown
  cv::imwrite((dir / "m.png").string(), img);
  EXPECT_EQ(row_values(load_occupancy_grid(dir / "m.png", {})), (std::vector<int>{-1}));
}

TEST(MapServer, ReadsBlockAndFlowYaml) {
  TempDir dir;
  write_text(dir / "block.yaml",
             "image: plan.pgm\nresolution: 0.1\norigin:\n  - -1.5\n  - 2.25\n  - 0.0\nnegate: 1\n"
             "occupied_thresh: 0.7\nfree_thresh: 0.2\nmode: scale\n");
  write_text(dir / "flow.yaml",
             "{image: plan.pgm, resolution: 0.1, origin: [-1.5, 2.25, 0.0], negate: true, "
             "occupied_thresh: 0.7, free_thresh: 0.2, mode: scale}\n");
  const MapServerParams a = load_map_server_yaml(dir / "block.yaml");
  const MapServerParams b = load_map_server_yaml(dir / "flow.yaml");
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.image, "plan.pgm");
  EXPECT_DOUBLE_EQ(a.resolution_m_per_px, 0.1);
  EXPECT_DOUBLE_EQ(a.origin_x_m, -1.5);
  EXPECT_DOUBLE_EQ(a.origin_y_m, 2.25);
  EXPECT_TRUE(a.negate);
  EXPECT_DOUBLE_EQ(a.occupied_thresh, 0.7);
  EXPECT_EQ(a.mode, MapMode::kScale);
}

TEST(MapServer, DefaultsWhenOptionalKeysAreMissing) {
  TempDir dir;
  write_text(dir / "m.yaml", "image: a.png\nresolution: 0.05\norigin: [0, 0, 0]\n");
  const MapServerParams p = load_map_server_yaml(dir / "m.yaml");
  EXPECT_FALSE(p.negate);
  EXPECT_DOUBLE_EQ(p.occupied_thresh, 0.65);
  EXPECT_DOUBLE_EQ(p.free_thresh, 0.196);
  EXPECT_EQ(p.mode, MapMode::kTrinary);
}

// Each malformed YAML names the file and what is wrong.
struct BadYaml {
  const char* text;
  const char* expected;  // substring of the message
};

class MapServerBadYaml : public ::testing::TestWithParam<BadYaml> {};

TEST_P(MapServerBadYaml, GivesAClearError) {
  TempDir dir;
  write_text(dir / "bad.yaml", GetParam().text);
  try {
    (void)load_map_server_yaml(dir / "bad.yaml");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(GetParam().expected), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MapServerBadYaml,
    ::testing::Values(
        BadYaml{"image: a.png\norigin: [0, 0, 0]\n", "missing required key 'resolution'"},
        BadYaml{"image: a.png\nresolution: fine\norigin: [0, 0, 0]\n", "'resolution' must be a number"},
        BadYaml{"image: a.png\nresolution: 0.05\norigin: [0, 0]\n", "3 numbers"},
        BadYaml{"image: a.png\nresolution: -1\norigin: [0, 0, 0]\n", "positive"},
        BadYaml{"image: a.png\nresolution: 0.05\norigin: [0, 0, 0.5]\n", "yaw"},
        BadYaml{"image: a.png\nresolution: 0.05\norigin: [0, 0, 0]\nmode: fancy\n", "trinary, scale, raw"},
        BadYaml{"image: a.png\nresolution: 0.05\norigin: [0, 0, 0]\nfree_thresh: 0.9\n", "thresholds"},
        BadYaml{"image: [a\n", "invalid YAML"}, BadYaml{"- just\n- a list\n", "mapping"},
        BadYaml{"", "mapping"}));

TEST(MapServer, MissingOrUndecodableImageIsAnError) {
  TempDir dir;
  EXPECT_THROW((void)load_occupancy_grid(dir / "none.png", {}), Error);
  write_text(dir / "junk.png", "not an image");
  try {
    (void)load_occupancy_grid(dir / "junk.png", {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("junk.png"), std::string::npos);
  }
}

TEST(MapServer, SavedImageLoadsBackToTheSameCells) {
  TempDir dir;
  OccupancyGrid g(3, 2, 0.05, {0, 0});
  g.set_value(0, 0, 0);
  g.set_value(1, 0, 100);
  g.set_value(2, 1, 0);
  save_occupancy_image(g, dir / "g.png");
  const OccupancyGrid back = load_occupancy_grid(dir / "g.png", {});
  EXPECT_EQ(back.values(), g.values());
}

}  // namespace
}  // namespace floorcue
