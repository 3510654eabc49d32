#include "core/localization/localizer_config.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"

namespace floorcue {
namespace {

TEST(LocalizerConfig, DefaultsAreThePapersTableTwo) {
  const LocalizerConfig c = parse_localizer_config("{}", "c.json");
  EXPECT_EQ(c.method, Method::kHsmcl);
  EXPECT_EQ(c.particles, 10000U);
  EXPECT_DOUBLE_EQ(c.motion.omni.sigma_forward, 0.15);
  EXPECT_DOUBLE_EQ(c.motion.omni.sigma_side, 0.15);
  EXPECT_DOUBLE_EQ(c.motion.omni.sigma_yaw, 0.15);
  EXPECT_DOUBLE_EQ(c.lidar.beam_end.sigma_obs_m, 6 * 0.05);  // 6 cells of the paper's map
  EXPECT_DOUBLE_EQ(c.lidar.beam_end.r_max_m, 15 * 0.05);
  EXPECT_DOUBLE_EQ(c.update.min_distance_m, 0.1);
  EXPECT_DOUBLE_EQ(c.update.min_rotation_rad, 0.03);
  EXPECT_DOUBLE_EQ(c.resampling.min_effective_fraction, 0.5);
  EXPECT_FALSE(c.initial_pose);
}

TEST(LocalizerConfig, ReadsEverySectionAndRoundTrips) {
  const std::string text = R"({
    "method": "smcl", "particles": 500, "seed": 9, "threads": 2,
    "motion": {"model": "diff_drive", "sigma_odom": [0.1, 0.2, 0.3], "alphas": [1, 2, 3, 4]},
    "update": {"min_distance_m": 0.2, "min_rotation_rad": 0.1},
    "lidar": {"sigma_obs_m": 0.5, "r_max_m": 1.0, "obstacles": "occupied", "max_beams": 60, "mask_dynamic": false},
    "semantic": {"not_visible_distance": 4, "confidence_thresholds": {"door": 0.8}, "visibility_bins": 24,
                 "rays_per_bin": 5},
    "recovery": {"mode": "fixed", "fraction": 0.01},
    "rooms": {"frames": 5, "min_probability": 0.6},
    "initial_pose": {"pose": [1, 2, 3], "std": [0.1, 0.1, 0.1]}
  })";
  const LocalizerConfig c = parse_localizer_config(text, "c.json");
  EXPECT_EQ(c.method, Method::kSmcl);
  EXPECT_EQ(c.motion.model, MotionModelKind::kDiffDrive);
  EXPECT_DOUBLE_EQ(c.motion.diff_drive.alpha4, 4.0);
  EXPECT_EQ(c.lidar.beam_end.obstacles, EdtObstacles::kOccupied);
  EXPECT_EQ(c.lidar.max_beams, 60U);
  EXPECT_DOUBLE_EQ(c.semantic.detections.confidence_thresholds.at("door"), 0.8);
  EXPECT_EQ(c.semantic.visibility_bins, 24);
  EXPECT_EQ(c.semantic.rays_per_bin, 5);
  EXPECT_EQ(c.recovery.mode, RecoveryMode::kFixed);
  EXPECT_EQ(c.rooms.frames, 5);
  ASSERT_TRUE(c.initial_pose);
  EXPECT_EQ(c.initial_pose->mean, (Pose2{1, 2, 3}));
  const LocalizerConfig back = parse_localizer_config(to_json(c).dump(), "back.json");
  EXPECT_EQ(to_json(back), to_json(c));
}

TEST(LocalizerConfig, RaysTimesBinsStayWithinTheVisibilityMapsLimit) {
  EXPECT_EQ(LocalizerConfig{}.semantic.rays_per_bin, 3);
  try {
    (void)parse_localizer_config("{\n  \"semantic\": {\"visibility_bins\": 36,\n    \"rays_per_bin\": 5}\n}",
                                 "c.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("c.json:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("/semantic/rays_per_bin"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("180"), std::string::npos) << e.what();
  }
}

TEST(LocalizerConfig, TyposAndBadValuesNameTheLineAndPointer) {
  const std::string text = "{\n  \"lidar\": {\n    \"sigma_obs\": 0.3\n  }\n}";
  try {
    (void)parse_localizer_config(text, "c.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("c.json:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("/lidar"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)parse_localizer_config(R"({"particles": 0})", "c.json"), Error);
  EXPECT_THROW((void)parse_localizer_config(R"({"method": "amcl"})", "c.json"), Error);
}

}  // namespace
}  // namespace floorcue
