#include "core/localization/lidar_scan.hpp"
#include "tests/support/test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace floorcue {
namespace {

using test::kPi;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

LogHeader two_lidars() {
  LogHeader h;
  h.lidars = {{"front", {0.25, 0.155, 0.785}, -kPi / 2, kPi / 2, 3, 0.05, 30.0},
              {"rear", {-0.25, -0.155, -2.356}, -kPi / 2, kPi / 2, 3, 0.05, 30.0}};
  return h;
}

TEST(BeamEnds, GoThroughTheMountingPose) {
  const LogHeader h = two_lidars();
  BeamEnds ends;
  // Beam 1 (angle 0) of the front lidar, 2 m: along the lidar's yaw 0.785 from (0.25, 0.155).
  append_beam_ends(h.lidars[0], ScanRecord{0, 0, {kNaN, 2.0, 0.01}}, ends);
  ASSERT_EQ(ends.size(), 1U);  // null and below range_min are skipped
  EXPECT_NEAR(ends.x_m[0], 0.25 + 2 * std::cos(0.785), 1e-6);
  EXPECT_NEAR(ends.y_m[0], 0.155 + 2 * std::sin(0.785), 1e-6);
  // Beam 0 (angle -pi/2) of the rear lidar, 1 m: direction -2.356 - pi/2.
  BeamEnds rear;
  append_beam_ends(h.lidars[1], ScanRecord{0, 1, {1.0, 31.0, -1.0}}, rear);
  ASSERT_EQ(rear.size(), 1U);  // above range_max and negative are skipped
  EXPECT_NEAR(rear.x_m[0], -0.25 + std::cos(-2.356 - kPi / 2), 1e-6);
  EXPECT_NEAR(rear.y_m[0], -0.155 + std::sin(-2.356 - kPi / 2), 1e-6);
}

TEST(ScanAssembler, MergesOneScanOfEveryLidar) {
  const LogHeader h = two_lidars();
  ScanAssembler a(h);
  EXPECT_TRUE(a.add(ScanRecord{1.0, 0, {1, 1, 1}}).empty());
  const auto merged = a.add(ScanRecord{1.01, 1, {2, 2, kNaN}});
  ASSERT_EQ(merged.size(), 1U);
  EXPECT_EQ(merged[0].ends.size(), 5U);
  EXPECT_DOUBLE_EQ(merged[0].t_s, 1.01);
  // Front twice in a row (rear silent): the first is emitted alone when the second comes.
  EXPECT_TRUE(a.add(ScanRecord{2.0, 0, {1, 1, 1}}).empty());
  const auto alone = a.add(ScanRecord{2.1, 0, {1, 1, 1}});
  ASSERT_EQ(alone.size(), 1U);
  EXPECT_EQ(alone[0].ends.size(), 3U);
  EXPECT_DOUBLE_EQ(alone[0].t_s, 2.0);
}

TEST(SubsampleBeams, KeepsEvenlySpacedBeams) {
  BeamEnds ends;
  for (int i = 0; i < 10; ++i) ends.push_back(i, 0);
  const BeamEnds four = subsample_beams(ends, 4);
  EXPECT_EQ(four.x_m, (std::vector<float>{0, 2, 5, 7}));  // floor(i * 10 / 4)
  EXPECT_EQ(subsample_beams(ends, 20).size(), 10U);
}

TEST(MaskBeams, DropsBeamsInsideADynamicObjectsCone) {
  // A person straight ahead of a forward camera at the origin, +-0.1 rad.
  const CameraInfo cam{"c", 640, 480, 600, 600, 320, 240, {0, 0, 0}};
  const DetectionCone cone = detection_cone(cam, {"person", 0.9, {320 - 600 * std::tan(0.1), 0, 320 + 600 * std::tan(0.1), 1}});
  BeamEnds ends;
  ends.push_back(3.0, 0.0);    // inside
  ends.push_back(3.0, 0.25);   // atan(0.25 / 3) = 0.083: inside
  ends.push_back(3.0, 0.4);    // 0.133: outside
  ends.push_back(-3.0, 0.0);   // behind
  const BeamEnds kept = mask_beams(ends, {cone});
  EXPECT_EQ(kept.y_m, (std::vector<float>{0.4F, 0.0F}));
  EXPECT_EQ(kept.x_m, (std::vector<float>{3.0F, -3.0F}));
}

}  // namespace
}  // namespace floorcue
