#include "core/sim/sensor_rig.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "core/common/error.hpp"
#include "core/common/json_text.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue::sim {
namespace {

nlohmann::ordered_json read_json(const std::filesystem::path& p) {
  return parse_json(test::read_text(p), p.string());
}

// The default rig is the real robot of ../shared/data/hsmcl-sensors, field for field.
TEST(SensorRig, DefaultIsTheRealYouBot) {
  FLOORCUE_REQUIRE_SHARED_DATA("hsmcl-sensors");
  const std::filesystem::path dir = test::shared_data_dir() / "hsmcl-sensors";
  const SensorRig rig = youbot_rig();
  ASSERT_EQ(rig.lidars.size(), 2U);
  const char* lasers[2] = {"front_laser", "rear_laser"};
  for (size_t i = 0; i < 2; ++i) {
    const auto j = read_json(dir / (std::string(lasers[i]) + ".config"));
    const LidarInfo& l = rig.lidars[i];
    EXPECT_EQ(l.id, j["name"].get<std::string>());
    EXPECT_EQ(l.count, j["num_beams"].get<int>());
    EXPECT_DOUBLE_EQ(l.angle_min_rad, j["angle_min"].get<double>());
    EXPECT_DOUBLE_EQ(l.angle_max_rad, j["angle_max"].get<double>());
    EXPECT_DOUBLE_EQ(l.pose.x_m, j["origin"][0].get<double>());
    EXPECT_DOUBLE_EQ(l.pose.y_m, j["origin"][1].get<double>());
    EXPECT_DOUBLE_EQ(l.pose.yaw_rad, j["origin"][2].get<double>());
  }
  ASSERT_EQ(rig.cameras.size(), 4U);
  for (size_t i = 0; i < 4; ++i) {
    const auto j = read_json(dir / ("cam" + std::to_string(i) + ".config"));
    const CameraInfo& c = rig.cameras[i];
    EXPECT_NEAR(c.pose.yaw_rad, j["yaw"].get<double>(), 1e-9) << "cam" << i;
    EXPECT_DOUBLE_EQ(c.fx_px, j["k"][0].get<double>());
    EXPECT_DOUBLE_EQ(c.cx_px, j["k"][2].get<double>());
    EXPECT_DOUBLE_EQ(c.fy_px, j["k"][4].get<double>());
    EXPECT_DOUBLE_EQ(c.cy_px, j["k"][5].get<double>());
    EXPECT_EQ(c.width_px, 640);
    EXPECT_EQ(c.height_px, 480);
  }
}

TEST(SensorRig, JsonRoundTripKeepsEveryField) {
  SensorRig rig = youbot_rig();
  rig.radius_m = 0.45;
  rig.lidar_hz = 7.5;
  rig.odometry.yaw_drift_rad_per_m = 0.02;
  rig.lidar_noise.dropout_probability = 0.2;
  rig.detector.confusion_probability = 0.5;
  rig.cameras.pop_back();
  const std::string text = dump_canonical(to_json(rig));
  const SensorRig back = parse_sensor_rig(text, "rig.json");
  EXPECT_EQ(dump_canonical(to_json(back)), text);
  EXPECT_EQ(back.lidars, rig.lidars);
  EXPECT_EQ(back.cameras, rig.cameras);
  EXPECT_DOUBLE_EQ(back.radius_m, 0.45);
  EXPECT_DOUBLE_EQ(back.detector.confusion_probability, 0.5);
}

TEST(SensorRig, ErrorsNameThePointer) {
  const std::string good = dump_canonical(to_json(youbot_rig()));
  auto error_of = [](const std::string& text) {
    try {
      (void)parse_sensor_rig(text, "rig.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  auto j = parse_json(good, "rig.json");
  j["cameras"][1]["id"] = "cam0";
  EXPECT_NE(error_of(dump_canonical(j)).find("/cameras/1/id"), std::string::npos)
      << error_of(dump_canonical(j));
  j = parse_json(good, "rig.json");
  j.erase("lidars");
  EXPECT_NE(error_of(dump_canonical(j)).find("lidars"), std::string::npos);
  j = parse_json(good, "rig.json");
  j["lidars"][0]["count"] = "many";
  EXPECT_NE(error_of(dump_canonical(j)).find("/lidars/0/count"), std::string::npos)
      << error_of(dump_canonical(j));
  j = parse_json(good, "rig.json");
  j["detector"]["max_rnage_m"] = 3;  // a typo is not silently ignored
  EXPECT_NE(error_of(dump_canonical(j)).find("max_rnage_m"), std::string::npos)
      << error_of(dump_canonical(j));
  EXPECT_NE(error_of("{\"format\": ").find("rig.json:1"), std::string::npos);
}

}  // namespace
}  // namespace floorcue::sim
