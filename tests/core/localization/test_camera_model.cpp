#include "core/localization/camera_model.hpp"
#include "tests/support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace floorcue {
namespace {

using test::kPi;

CameraInfo camera(double yaw) { return {"c", 640, 480, 600.0, 600.0, 320.0, 240.0, {0.1, 0.0, yaw}}; }

TEST(CameraModel, BearingOfAColumnFollowsTheSpec) {
  const CameraInfo c = camera(0.0);
  EXPECT_DOUBLE_EQ(c.column_bearing_rad(320.0), 0.0);          // optical axis
  EXPECT_DOUBLE_EQ(c.column_bearing_rad(320.0 - 600.0), kPi / 4);  // left is positive
  EXPECT_DOUBLE_EQ(c.column_bearing_rad(920.0), -kPi / 4);
}

TEST(CameraModel, ConeOfABoxIsBetweenItsEdgeColumnsInBase) {
  // Box from column 320 - 600 tan(0.3) to 320 + 600 tan(0.1): edges at +0.3 and -0.1 rad in
  // the camera, which looks left (yaw pi/2): +0.3 + pi/2 and -0.1 + pi/2 in base.
  const CameraInfo c = camera(kPi / 2);
  const Detection d{"door", 0.9, {320 - 600 * std::tan(0.3), 10, 320 + 600 * std::tan(0.1), 50}};
  const DetectionCone cone = detection_cone(c, d);
  EXPECT_NEAR(cone.right_rad, kPi / 2 - 0.1, 1e-12);
  EXPECT_NEAR(cone.width_rad, 0.4, 1e-12);
  EXPECT_NEAR(cone.center_rad(), kPi / 2 + 0.1, 1e-12);  // the bisector of the two rays
  EXPECT_EQ(cone.apex_m, Point2(0.1, 0.0));
  // Swapped columns give the same cone.
  const Detection swapped{"door", 0.9, {d.bbox_px[2], 10, d.bbox_px[0], 50}};
  EXPECT_NEAR(detection_cone(c, swapped).center_rad(), cone.center_rad(), 1e-12);
}

TEST(CameraModel, ConeContainsPointsBetweenItsRays) {
  const CameraInfo c = camera(kPi);  // looking backwards, across the +-pi seam
  const Detection d{"person", 0.9, {320 - 600 * std::tan(0.2), 0, 320 + 600 * std::tan(0.2), 1}};
  const DetectionCone cone = detection_cone(c, d);
  EXPECT_TRUE(cone.contains({-2.0, 0.0}));
  EXPECT_TRUE(cone.contains({-2.0, 0.3}));    // atan(0.3 / 2.1) = 0.142 < 0.2
  EXPECT_FALSE(cone.contains({-2.0, 0.6}));   // 0.278 > 0.2
  EXPECT_FALSE(cone.contains({2.0, 0.0}));    // in front of the robot
}

}  // namespace
}  // namespace floorcue
