// `floorcue calibrate`'s fit (core/eval/calibration.hpp): errors drawn from the omni motion
// model with known alphas give those alphas back.
#include "core/eval/calibration.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "core/localization/motion_model.hpp"
#include "core/map/native_format.hpp"
#include "core/sim/simulator.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

std::vector<MotionSample> samples_from(const OmniMotionConfig& truth, uint64_t seed, int n) {
  const OmniMotionModel model(truth);
  Rng rng(seed);
  std::vector<MotionSample> out;
  for (int i = 0; i < n; ++i) {
    // Chunks as a robot makes them: mostly driving (0.1-1 m), some turning in place, some both.
    const double kind = rng.uniform();
    const double t = kind < 0.2 ? 0.0 : rng.uniform(0.1, 1.0);
    const double r = kind < 0.6 ? rng.uniform(-0.05, 0.05) : rng.uniform(-1.0, 1.0);
    const double b = rng.uniform(-0.3, 0.3);  // an omnidirectional robot also moves a little sideways
    const Pose2 u{t * std::cos(b), t * std::sin(b), r};
    out.push_back(motion_sample(u, model.sample({}, u, rng)));
  }
  return out;
}

TEST(Calibration, RecoversTheAlphasOfTheOmniModel) {
  for (const OmniMotionConfig truth : {OmniMotionConfig{0.01, 0.002, 0.02, 0.005, 0.004, {}},
                                       OmniMotionConfig{0.05, 0.01, 0.0025, 0.0, 0.01, {}}}) {
    const OmniMotionConfig fit = fit_omni_alphas(samples_from(truth, 7, 20000), {}).omni;
    const double a[] = {truth.alpha1, truth.alpha2, truth.alpha3, truth.alpha4, truth.alpha5};
    const double f[] = {fit.alpha1, fit.alpha2, fit.alpha3, fit.alpha4, fit.alpha5};
    for (int j = 0; j < 5; ++j) {
      // Within 10 % of the true value, or within 1e-4 of a true 0.
      EXPECT_NEAR(f[j], a[j], std::max(0.1 * a[j], 1e-4)) << "alpha" << j + 1;
    }
  }
}

TEST(Calibration, TheErrorsAreAlongAndSidewaysToTheDirectionOfTravel) {
  // Odometry says 1 m straight ahead; the truth went 0.9 m ahead, 0.1 m to the left and turned 0.05.
  const MotionSample s = motion_sample({1.0, 0.0, 0.0}, {0.9, 0.1, 0.05});
  EXPECT_NEAR(s.along_m, -0.1, 1e-12);
  EXPECT_NEAR(s.strafe_m, 0.1, 1e-12);
  EXPECT_NEAR(s.rot_rad, 0.05, 1e-12);
  // The same motion seen by a robot driving sideways (+y): along is y, sideways is -x.
  const MotionSample side = motion_sample({0.0, 1.0, 0.0}, {-0.1, 0.9, 0.0});
  EXPECT_NEAR(side.along_m, -0.1, 1e-12);
  EXPECT_NEAR(side.strafe_m, 0.1, 1e-12);
}

TEST(Calibration, AFloorIsNotFittedAway) {
  // Errors that are all floor: the alphas go to 0, they do not absorb it; with a minimum they
  // stop there, and the fit says so.
  OmniMotionConfig truth{0, 0, 0, 0, 0, {0.01, 0.005}};
  const std::vector<MotionSample> samples = samples_from(truth, 3, 5000);
  const OmniMotionConfig fit = fit_omni_alphas(samples, truth.floor).omni;
  EXPECT_LT(fit.alpha1 + fit.alpha2 + fit.alpha3 + fit.alpha4 + fit.alpha5, 2e-4);
  AlphaPrior no_prior;
  no_prior.weight = 0.0;
  const AlphaFit at_min = fit_omni_alphas(samples, truth.floor, &no_prior);
  for (size_t j = 0; j < 5; ++j) {
    EXPECT_TRUE(at_min.at_min[j]) << "alpha" << j + 1;
    EXPECT_DOUBLE_EQ(alphas_of(at_min.omni)[j], no_prior.min_alpha) << "alpha" << j + 1;
  }
}

TEST(Calibration, ThePriorCostsLittleWhereTheDataSpeak) {
  const OmniMotionConfig truth{0.01, 0.002, 0.02, 0.005, 0.004, {}};
  const AlphaPrior prior;  // the defaults' alphas, 10 pseudo-chunks each
  const OmniMotionConfig fit = fit_omni_alphas(samples_from(truth, 7, 20000), {}, &prior).omni;
  const std::array<double, 5> a = alphas_of(truth), f = alphas_of(fit);
  for (size_t j = 0; j < 5; ++j) EXPECT_NEAR(f[j], a[j], 0.1 * a[j]) << "alpha" << j + 1;
}

// Issue 26: on a real run with heading drift on straight segments, the maximum-likelihood
// alpha2 (rot<-trans) went to 5.5e-220. Driving straight only: nothing excites alpha1 and
// alpha4, and the rotation errors are below the floor, so the likelihood alone sends alpha1,
// alpha2 and alpha4 towards 0; the prior keeps them sensible, and the fit says where it sits at
// its minimum.
TEST(Calibration, NoAlphaUnderflowsWhereTheDataSayNothing) {
  Rng rng(5);
  std::vector<MotionSample> straight;
  for (int i = 0; i < 3000; ++i) {
    MotionSample s;
    s.t_m = rng.uniform(0.1, 0.3);
    // The model's errors, floor included: 5 and 3 cm per m driven, the 1 cm floor.
    s.along_m = rng.normal(0.0, std::sqrt(0.05 * 0.05 * s.t_m * s.t_m + 1e-4));
    s.strafe_m = rng.normal(0.0, std::sqrt(0.03 * 0.03 * s.t_m * s.t_m + 1e-4));
    s.rot_rad = rng.normal(0.0, 0.001);  // below the 0.005 rad floor
    straight.push_back(s);
  }
  const MotionNoiseFloor floor{0.01, 0.005};
  const AlphaFit ml = fit_omni_alphas(straight, floor);
  EXPECT_LT(ml.omni.alpha2, 1e-12) << "the likelihood alone (the old fit) sends alpha2 to 0";
  const AlphaPrior prior;
  const AlphaFit map = fit_omni_alphas(straight, floor, &prior);
  const std::array<double, 5> f = alphas_of(map.omni);
  for (size_t j = 0; j < 5; ++j) EXPECT_GE(f[j], prior.min_alpha) << "alpha" << j + 1;
  // No turning at all: alpha1 and alpha4 are the prior's.
  EXPECT_NEAR(map.omni.alpha1, prior.alpha[0], 1e-9);
  EXPECT_NEAR(map.omni.alpha4, prior.alpha[3], 1e-9);
  // alpha2: the data push it down, the prior holds it well above an underflow, and below the
  // prior's; alpha3 and alpha5 are the data's.
  EXPECT_LT(map.omni.alpha2, 0.1 * prior.alpha[1]);
  EXPECT_NEAR(std::sqrt(map.omni.alpha3), 0.05, 0.01);
  EXPECT_NEAR(std::sqrt(map.omni.alpha5), 0.03, 0.01);
}

// Beams at r_max hit what the map does not hold (people): they cost the same at every pose,
// and the robust sigma leaves them out; below one map cell it is the cell.
TEST(Calibration, TheRobustSigmaLeavesOutBeamsAtRMax) {
  CalibrationData data;
  data.motion = {MotionSample{0.2, 0.0, 0.01, 0.0, 0.0}};
  data.r_max_m = 0.45;
  data.cell_m = 0.05;
  for (int scan = 0; scan < 10; ++scan) {
    double sum = 0.0;
    for (int k = 0; k < 100; ++k) {
      const float d = k < 80 ? 0.08F : 0.45F;  // 20 % of the beams on people
      data.beam_distance_m.push_back(d);
      sum += static_cast<double>(d) * static_cast<double>(d);
    }
    data.scan_mean_sq_m2.push_back(sum / 100);
    data.beams += 100;
  }
  const CalibrationResult r = calibrate(data, LocalizerConfig{});
  EXPECT_NEAR(r.sigma_obs_m, 0.08, 1e-6);
  EXPECT_NEAR(r.sigma_ml_m, std::sqrt(0.8 * 0.08 * 0.08 + 0.2 * 0.45 * 0.45), 1e-6);
  EXPECT_NEAR(r.beams_at_r_max, 0.2, 1e-9);
  for (float& d : data.beam_distance_m) d = std::min(d, 0.02F);
  EXPECT_NEAR(calibrate(data, LocalizerConfig{}).sigma_obs_m, 0.05, 1e-12) << "one map cell at least";
}

// Issue 26: heading drift on straight runs (a wheel slightly smaller than the other) must end
// up in alpha2, rot<-trans. A simulated run of the demo office whose odometry is exact but for
// a heading drift per metre driven (drawn once for the log): the fitted model's rotation
// variance over the straight chunks is the drift's, and alpha2 carries it.
TEST(Calibration, RecoversTheHeadingDriftOfStraightRuns) {
  const std::filesystem::path map_path = test::source_dir() / "maps/demo-office/demo-office.floorcue.json";
  const SemanticMap map = load_semantic_map(map_path);
  test::TempDir tmp;
  sim::SimulationConfig c;
  c.seed = 1;
  c.duration_s = 90.0;
  c.rig.odometry = sim::OdometryNoise::exact();
  c.rig.odometry.yaw_drift_rad_per_m = 0.05;  // the std of the per-log drift
  (void)sim::simulate_to_file(map, c, tmp / "drift.jsonl");
  const LocalizerConfig base;
  const CalibrationData data = collect_calibration_data(map, 0, {tmp / "drift.jsonl"}, base);
  // The drift as the log has it: every chunk's rotation error is drift x distance (least squares).
  double et = 0.0, tt = 0.0;
  for (const MotionSample& m : data.motion) et += m.rot_rad * m.t_m, tt += m.t_m * m.t_m;
  const double drift = et / tt;
  ASSERT_GT(std::abs(drift), 0.08) << "seed 1 draws a drift well above the floor per chunk";
  const CalibrationResult fit = calibrate(data, base);
  EXPECT_FALSE(fit.alpha_at_min[1]);
  // The model's rotation std over a chunk of the rms length driving straight: the drift's.
  const double t = std::sqrt(tt / static_cast<double>(data.motion.size()));
  const double fr = base.motion.floor.rotation_rad;
  EXPECT_NEAR(std::sqrt(fit.omni.alpha2 * t * t + fr * fr) / (std::abs(drift) * t), 1.0, 0.15)
      << "drift " << drift << " rad/m, alpha2 " << fit.omni.alpha2 << ", chunks of " << t << " m";
}

}  // namespace
}  // namespace floorcue
