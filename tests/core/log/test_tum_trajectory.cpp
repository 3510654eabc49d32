#include "core/log/tum_trajectory.hpp"

#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

TEST(TumTrajectory, LineIsTimePositionAndYawQuaternion) {
  // yaw pi/2: q = (0, 0, sin(pi/4), cos(pi/4)).
  EXPECT_EQ(to_tum_line(12.5, {1.0, -2.25, std::numbers::pi / 2}),
            "12.500000000 1.000000 -2.250000 0 0 0 0.707106781 0.707106781");
  // yaw pi and -pi are the same rotation and give the same line.
  EXPECT_EQ(to_tum_line(0, {0, 0, std::numbers::pi}), to_tum_line(0, {0, 0, -std::numbers::pi}));
}

TEST(TumTrajectory, ReadsBackWhatItWrites) {
  test::TempDir tmp;
  TumWriter w(tmp / "est.tum");
  const std::vector<Pose2> poses = {{0, 0, 0}, {1.5, -3.25, 3.1}, {-7, 2, -3.1}, {4, 4, -1.2}};
  for (size_t i = 0; i < poses.size(); ++i) w.write(static_cast<double>(i) * 0.1, poses[i]);
  w.close();
  const auto back = read_tum(tmp / "est.tum");
  ASSERT_EQ(back.size(), poses.size());
  for (size_t i = 0; i < poses.size(); ++i) {
    EXPECT_NEAR(back[i].t_s, static_cast<double>(i) * 0.1, 1e-9);
    EXPECT_NEAR(back[i].pose.x_m, poses[i].x_m, 1e-6);
    EXPECT_NEAR(back[i].pose.y_m, poses[i].y_m, 1e-6);
    EXPECT_NEAR(wrap_angle(back[i].pose.yaw_rad - poses[i].yaw_rad), 0.0, 1e-8);
  }
}

TEST(TumTrajectory, ErrorsNameTheLine) {
  test::TempDir tmp;
  test::write_text(tmp / "bad.tum", "# comment\n1 2 3 0 0 0 0 1\n2 3 4 0 0\n");
  try {
    (void)read_tum(tmp / "bad.tum");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.tum:3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace floorcue
