// `floorcue calibrate`'s fit (core/eval/calibration.hpp): errors drawn from the omni motion
// model with known alphas give those alphas back.
#include "core/eval/calibration.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/localization/motion_model.hpp"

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
    const OmniMotionConfig fit = fit_omni_alphas(samples_from(truth, 7, 20000), {});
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
  // Errors that are all floor: the alphas go to 0, they do not absorb it.
  OmniMotionConfig truth{0, 0, 0, 0, 0, {0.01, 0.005}};
  const OmniMotionConfig fit = fit_omni_alphas(samples_from(truth, 3, 5000), truth.floor);
  EXPECT_LT(fit.alpha1 + fit.alpha2 + fit.alpha3 + fit.alpha4 + fit.alpha5, 2e-4);
}

}  // namespace
}  // namespace floorcue
