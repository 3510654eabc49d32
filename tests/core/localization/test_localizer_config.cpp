#include "core/localization/localizer_config.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"

namespace floorcue {
namespace {

TEST(LocalizerConfig, DefaultsAreTableTwoWhereRealRunsAgreeAndDocumentedWhereNot) {
  const LocalizerConfig c = parse_localizer_config("{}", "c.json");
  EXPECT_EQ(c.method, Method::kHsmcl);
  EXPECT_EQ(c.particles, 10000U);
  // The cross-coupled omni model, 0.15 (std per unit) on every term; the paper's own model
  // is kept as omni_paper with Table II's sigma_odom (docs/localizer.md, issue 17).
  EXPECT_EQ(c.motion.model, MotionModelKind::kOmni);
  for (double a : {c.motion.omni.alpha1, c.motion.omni.alpha2, c.motion.omni.alpha3, c.motion.omni.alpha4,
                   c.motion.omni.alpha5}) {
    EXPECT_DOUBLE_EQ(a, 0.15 * 0.15);
  }
  EXPECT_DOUBLE_EQ(c.motion.paper_omni.sigma_forward, 0.15);
  EXPECT_DOUBLE_EQ(c.motion.paper_omni.sigma_side, 0.15);
  EXPECT_DOUBLE_EQ(c.motion.paper_omni.sigma_yaw, 0.15);
  EXPECT_DOUBLE_EQ(c.motion.floor.translation_m, 0.01);
  EXPECT_DOUBLE_EQ(c.motion.floor.rotation_rad, 0.005);
  // Beam-end: 0.1 m and 0.45 m, not Table II's 6 and 15 cells (0.3 m, 0.75 m).
  EXPECT_DOUBLE_EQ(c.lidar.beam_end.sigma_obs_m, 0.1);
  EXPECT_DOUBLE_EQ(c.lidar.beam_end.r_max_m, 0.45);
  EXPECT_DOUBLE_EQ(c.update.min_distance_m, 0.1);
  EXPECT_DOUBLE_EQ(c.update.min_rotation_rad, 0.03);
  EXPECT_DOUBLE_EQ(c.resampling.min_effective_fraction, 0.5);
  // KLD-sampling off; when on, never below the 2,000 particles of tracking (docs/localizer.md).
  EXPECT_FALSE(c.resampling.kld.enabled);
  EXPECT_EQ(c.resampling.kld.min_particles, 2000U);
  EXPECT_DOUBLE_EQ(c.semantic.model.outlier_probability, 0.05);
  EXPECT_TRUE(c.semantic.gate_on_motion);
  EXPECT_DOUBLE_EQ(c.rooms.uniform_fraction, 0.1);
  EXPECT_FALSE(c.initial_pose);
}

TEST(LocalizerConfig, EachMotionModelTakesItsOwnAlphas) {
  const LocalizerConfig omni =
      parse_localizer_config(R"({"motion": {"alphas": [1, 2, 3, 4, 5], "noise_floor": [0.02, 0.01]}})", "c.json");
  EXPECT_EQ(omni.motion.model, MotionModelKind::kOmni);
  EXPECT_DOUBLE_EQ(omni.motion.omni.alpha5, 5.0);
  EXPECT_DOUBLE_EQ(omni.motion.floor.translation_m, 0.02);
  const LocalizerConfig paper = parse_localizer_config(R"({"motion": {"model": "omni_paper"}})", "c.json");
  EXPECT_EQ(paper.motion.model, MotionModelKind::kPaperOmni);
  EXPECT_EQ(parse_localizer_config(to_json(paper).dump(), "back.json").motion.model, MotionModelKind::kPaperOmni);
  // Four alphas for omni, five for diff_drive: an error at the pointer, not a silent misreading.
  for (const char* text : {"{\n  \"motion\": {\"model\": \"omni\",\n  \"alphas\": [1, 2, 3, 4]}\n}",
                           "{\n  \"motion\": {\"model\": \"diff_drive\",\n  \"alphas\": [1, 2, 3, 4, 5]}\n}"}) {
    try {
      (void)parse_localizer_config(text, "c.json");
      FAIL() << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("c.json:3"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("/motion/alphas"), std::string::npos) << e.what();
    }
  }
}

TEST(LocalizerConfig, ReadsEverySectionAndRoundTrips) {
  const std::string text = R"({
    "method": "smcl", "particles": 500, "seed": 9, "threads": 2,
    "motion": {"model": "diff_drive", "sigma_odom": [0.1, 0.2, 0.3], "alphas": [1, 2, 3, 4], "noise_floor": [0, 0]},
    "update": {"min_distance_m": 0.2, "min_rotation_rad": 0.1},
    "lidar": {"sigma_obs_m": 0.5, "r_max_m": 1.0, "obstacles": "occupied", "max_beams": 60, "mask_dynamic": false},
    "semantic": {"not_visible_distance": 4, "confidence_thresholds": {"door": 0.8}, "visibility_bins": 24,
                 "rays_per_bin": 5},
    "resampling": {"kld": {"enabled": true, "epsilon": 0.1, "min_particles": 50}},
    "recovery": {"mode": "fixed", "fraction": 0.01},
    "rooms": {"frames": 5, "min_probability": 0.6, "uniform_fraction": 0.2},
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
  EXPECT_DOUBLE_EQ(c.rooms.uniform_fraction, 0.2);
  EXPECT_TRUE(c.resampling.kld.enabled);
  EXPECT_EQ(c.resampling.kld.min_particles, 50U);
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
  EXPECT_THROW((void)parse_localizer_config(R"({"method": "ekf"})", "c.json"), Error);
}

TEST(LocalizerConfig, TheAmclSectionHoldsNav2sParametersWithNav2sDefaults) {
  const LocalizerConfig d = parse_localizer_config(R"({"method": "amcl"})", "c.json");
  EXPECT_EQ(d.method, Method::kAmcl);
  EXPECT_EQ(d.amcl.min_particles, 500U);
  EXPECT_DOUBLE_EQ(d.amcl.pf_err, 0.05);
  EXPECT_DOUBLE_EQ(d.amcl.pf_z, 0.99);
  EXPECT_DOUBLE_EQ(d.amcl.update_min_d_m, 0.25);
  EXPECT_DOUBLE_EQ(d.amcl.update_min_a_rad, 0.2);
  EXPECT_EQ(d.amcl.resample_interval, 1);
  EXPECT_DOUBLE_EQ(d.amcl.recovery_alpha_slow, 0.0);
  EXPECT_DOUBLE_EQ(d.amcl.recovery_alpha_fast, 0.0);
  for (double a : {d.amcl.motion.alpha1, d.amcl.motion.alpha2, d.amcl.motion.alpha3, d.amcl.motion.alpha4,
                   d.amcl.motion.alpha5}) {
    EXPECT_DOUBLE_EQ(a, 0.2);
  }
  EXPECT_DOUBLE_EQ(d.amcl.motion.floor.translation_m, 0.0);
  EXPECT_EQ(d.amcl.max_beams, 60U);
  EXPECT_DOUBLE_EQ(d.amcl.laser.z_hit, 0.5);
  EXPECT_DOUBLE_EQ(d.amcl.laser.z_rand, 0.5);
  EXPECT_DOUBLE_EQ(d.amcl.laser.sigma_hit_m, 0.2);
  EXPECT_DOUBLE_EQ(d.amcl.laser.max_dist_m, 2.0);
  // Table VI's AMCL tracking: adaptive 1,500 to 5,000 particles.
  const LocalizerConfig t = parse_localizer_config(
      R"({"method": "amcl", "particles": 5000, "amcl": {"min_particles": 1500, "recovery_alpha_slow": 0.001,
          "recovery_alpha_fast": 0.1, "alpha5": 0.1, "sigma_hit": 0.1, "update_min_d": 0.2}})",
      "c.json");
  EXPECT_EQ(t.amcl.min_particles, 1500U);
  EXPECT_DOUBLE_EQ(t.amcl.recovery_alpha_fast, 0.1);
  EXPECT_DOUBLE_EQ(t.amcl.motion.alpha5, 0.1);
  EXPECT_DOUBLE_EQ(t.amcl.laser.sigma_hit_m, 0.1);
  EXPECT_DOUBLE_EQ(t.amcl.update_min_d_m, 0.2);
  const LocalizerConfig back = parse_localizer_config(to_json(t).dump(), "back.json");
  EXPECT_EQ(to_json(back), to_json(t));
  EXPECT_EQ(back.amcl.min_particles, 1500U);
  // A typo or a bad value: the line and the JSON pointer.
  for (const char* text : {"{\n  \"amcl\": {\n    \"min_particle\": 1500\n  }\n}",
                           "{\n  \"amcl\": {\n    \"min_particles\": 0\n  }\n}"}) {
    try {
      (void)parse_localizer_config(text, "c.json");
      FAIL() << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("c.json:"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("/amcl"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace floorcue
