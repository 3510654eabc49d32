#include "core/localization/semantic_model.hpp"
#include "tests/support/test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace floorcue {
namespace {

using test::kPi;

// A 4 x 4 grid of 1 m cells, origin (0, 0); 36 bins; three classes.
struct Fixture {
  OccupancyGrid grid{4, 4, 1.0, {0, 0}, 0};
  BearingMasks masks{4, 4, 36, 3};
  Fixture() {
    // Cell (col 1, row 2) = world [1, 2) x [1, 2): class 0 ("door") visible at 90 degrees
    // (bin 9) and 180 degrees (bin 18); class 1 visible at 0 degrees; class 2 not visible.
    masks.set(1, 2, 0, (uint64_t{1} << 9) | (uint64_t{1} << 18));
    masks.set(1, 2, 1, uint64_t{1});
  }
};

TEST(SemanticModel, DistanceAndLikelihoodForAKnownVisibilityCell) {
  const Fixture f;
  const SemanticModel m(f.masks, f.grid, {10.0, 0.0});
  const Pose2 at{1.5, 1.5, 0.0};
  // A door seen straight to the left (+pi/2) by a robot facing +x: matches bin 9, d = 0.
  EXPECT_NEAR(m.distance(at, {0, kPi / 2}), 0.0, 1e-6);
  EXPECT_NEAR(m.likelihood(at, {{0, kPi / 2}}), 1.0, 1e-6);
  // Seen at +pi/2 + 0.2 rad: d = 1 - cos(0.2), p = exp(-d) (Eq. 4 and 5).
  EXPECT_NEAR(m.distance(at, {0, kPi / 2 + 0.2}), 1 - std::cos(0.2), 1e-6);
  EXPECT_NEAR(m.likelihood(at, {{0, kPi / 2 + 0.2}}), std::exp(-(1 - std::cos(0.2))), 1e-6);
  // The robot turned by -pi/2 (facing -y): the door to its left is now at world 0: the
  // nearest visible bin is 90 degrees away, d = 1 - cos(pi/2) = 1.
  EXPECT_NEAR(m.distance({1.5, 1.5, -kPi / 2}, {0, kPi / 2}), 1.0, 1e-6);
  // Class 2 is not visible from this cell: the documented penalty.
  EXPECT_NEAR(m.distance(at, {2, 0.0}), 10.0, 1e-6);
  // Off the map too.
  EXPECT_NEAR(m.distance({-5, 1.5, 0}, {0, kPi / 2}), 10.0, 1e-6);
}

TEST(SemanticModel, CuesCombineByTheirGeometricMean) {
  const Fixture f;
  const SemanticModel m(f.masks, f.grid, {10.0, 0.0});
  const Pose2 at{1.5, 1.5, 0.3};
  const std::vector<SemanticCue> cues = {{0, kPi / 2 - 0.1}, {1, 0.5}, {2, 1.0}};
  double product = 1.0;
  for (const auto& c : cues) product *= std::exp(-m.distance(at, c));
  EXPECT_NEAR(m.likelihood(at, cues), std::cbrt(product), 1e-9);  // Eq. (6), K = 3
  // By hand: world bearings 0.3 + (pi/2 - 0.1) -> 0.2 from bin 9; 0.3 + 0.5 = 0.8 from bin 0.
  const double d = (1 - std::cos(0.2)) + (1 - std::cos(0.8)) + 10.0;
  EXPECT_NEAR(m.likelihood(at, cues), std::exp(-d / 3), 1e-6);
}

TEST(SemanticModel, AnOutlierFloorBoundsWhatOneWrongCueCosts) {
  // p_k = (1 - e) exp(-d_k) + e: a cue of a class not visible from here (a false or confused
  // detection) costs a factor of about 1 / e, not exp(10).
  const Fixture f;
  const double e = 0.05;
  const SemanticModel m(f.masks, f.grid, {10.0, e});
  const Pose2 at{1.5, 1.5, 0.0};
  EXPECT_NEAR(m.likelihood(at, {{0, kPi / 2}}), 1.0, 1e-6);
  EXPECT_NEAR(m.likelihood(at, {{2, 0.0}}), (1 - e) * std::exp(-10.0) + e, 1e-9);
  const double p_off = (1 - e) * std::exp(-(1 - std::cos(0.2))) + e;
  EXPECT_NEAR(m.likelihood(at, {{0, kPi / 2 + 0.2}}), p_off, 2e-3);  // the table: the nearest of 1025 cosines
  // Still the geometric mean over cues (Eq. 6), of the mixture's likelihoods.
  EXPECT_NEAR(m.likelihood(at, {{0, kPi / 2}, {2, 0.0}}), std::sqrt((1 - e) * std::exp(-10.0) + e), 1e-6);
  // Outliers must be a probability below 1.
  EXPECT_THROW(SemanticModel(f.masks, f.grid, {10.0, 1.0}), std::exception);
}

TEST(SemanticModel, WithoutOutliersTheTableIsThePapersModelExactly) {
  const Fixture f;
  const SemanticModel m(f.masks, f.grid, {10.0, 0.0});
  // Eq. (4) by hand: the door is visible in bins 9 and 18 (pi/2 and pi), so a cue at world
  // bearing w has d = 1 - max(cos(w - pi/2), cos(w - pi)). Seen from yaw 0.4, at base bearing
  // b^: w = 0.4 + b^. Around the whole circle, including where bin 18 is the nearer one.
  const double yaw = 0.4;
  int nearer_18 = 0;
  for (double w = -3.1; w <= 3.1; w += 0.13) {
    const double to_9 = std::cos(w - kPi / 2);
    const double to_18 = std::cos(w - kPi);
    nearer_18 += to_18 > to_9 ? 1 : 0;
    const double expected = 1 - std::max(to_9, to_18);
    EXPECT_NEAR(m.distance({1.5, 1.5, yaw}, {0, w - yaw}), expected, 1e-6) << "world bearing " << w;
  }
  EXPECT_GT(nearer_18, 10);  // both bins were the nearest somewhere
  EXPECT_NEAR(m.distance({1.5, 1.5, 0.0}, {0, kPi / 2 + 0.3}), 1 - std::cos(0.3), 1e-6);
  // Opposite both visible bins (w = -pi/4): d = 1 - cos(3 pi / 4), the largest it gets here.
  EXPECT_NEAR(m.distance({1.5, 1.5, 0.0}, {0, -kPi / 4}), 1 + std::sqrt(0.5), 1e-6);
}

TEST(SemanticModel, RejectsAVisibilityMapOfAnotherSize) {
  const Fixture f;
  const BearingMasks other(3, 4, 36, 3);
  EXPECT_THROW(SemanticModel(other, f.grid, {}), std::exception);
}

TEST(DetectionInterpreter, DropsUnconfidentAndRoutesDynamicClasses) {
  std::vector<ObjectClass> classes = {{"door", {}, 0.7, false}, {"person", {}, 0.5, true}, {"plant", {}, {}, false}};
  LogHeader h;
  h.cameras = {{"cam1", 640, 480, 600, 600, 320, 240, {0, 0, -kPi / 2}}};
  DetectionConfig cfg;
  cfg.default_confidence_threshold = 0.4;  // for "plant", which has none in the map
  const DetectionInterpreter in(classes, h, cfg);
  DetectionFrame frame = in.start_frame(3.0);
  in.add({3.0, 0,
          {{"door", 0.69, {300, 0, 340, 1}},     // below tau = 0.7
           {"door", 0.71, {320, 0, 320, 1}},     // bearing -pi/2 in base
           {"person", 0.8, {0, 0, 100, 1}},      // dynamic: a mask, not a cue
           {"plant", 0.45, {320, 0, 320, 1}},    // above the default
           {"chair", 0.99, {0, 0, 1, 1}}}},      // not a map class
         frame);
  ASSERT_EQ(frame.cues.size(), 2U);
  EXPECT_EQ(frame.cues[0].class_index, 0);
  EXPECT_NEAR(frame.cues[0].bearing_rad, -kPi / 2, 1e-12);
  EXPECT_EQ(frame.cues[1].class_index, 2);
  EXPECT_EQ(frame.dynamic_cones.size(), 1U);
  EXPECT_EQ(frame.unknown_class_detections, 1);
  EXPECT_EQ(frame.class_counts, (std::vector<float>{1, 1, 1}));
  cfg.confidence_thresholds["door"] = 0.6;  // the config overrides the map
  const DetectionInterpreter in2(classes, h, cfg);
  EXPECT_DOUBLE_EQ(in2.threshold(0), 0.6);
}

}  // namespace
}  // namespace floorcue
