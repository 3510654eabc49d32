#pragma once

#include <cmath>
#include <numbers>

namespace floorcue {

// A planar pose (x, y, yaw): metres and radians, yaw counter-clockwise from +x (REP-103).
struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
  friend bool operator==(const Pose2&, const Pose2&) = default;
};

// The angle in (-pi, pi] equal to `angle_rad` modulo 2 pi.
[[nodiscard]] inline double wrap_angle(double angle_rad) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  double a = std::fmod(angle_rad, kTwoPi);  // (-2 pi, 2 pi)
  if (a > std::numbers::pi) a -= kTwoPi;
  if (a <= -std::numbers::pi) a += kTwoPi;
  return a;
}

// wrap_angle() for an angle already within (-3 pi, 3 pi], e.g. a difference of two wrapped
// angles: two comparisons instead of a division.
[[nodiscard]] inline double wrap_angle_near(double angle_rad) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  if (angle_rad > std::numbers::pi) angle_rad -= kTwoPi;
  if (angle_rad <= -std::numbers::pi) angle_rad += kTwoPi;
  return angle_rad;
}

// SE(2) composition a (+) b: the pose b, given in the frame of a, expressed in a's parent frame.
[[nodiscard]] inline Pose2 compose(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.yaw_rad);
  const double s = std::sin(a.yaw_rad);
  return {a.x_m + c * b.x_m - s * b.y_m, a.y_m + s * b.x_m + c * b.y_m, wrap_angle(a.yaw_rad + b.yaw_rad)};
}

// SE(2) inverse: compose(a, inverse(a)) is the identity.
[[nodiscard]] inline Pose2 inverse(const Pose2& a) {
  const double c = std::cos(a.yaw_rad);
  const double s = std::sin(a.yaw_rad);
  return {-c * a.x_m - s * a.y_m, s * a.x_m - c * a.y_m, wrap_angle(-a.yaw_rad)};
}

// The motion from a to b in a's frame (a^-1 (+) b): what an odometry increment is. The yaw
// difference is wrapped, so a turn across +-pi is a small increment.
[[nodiscard]] inline Pose2 between(const Pose2& a, const Pose2& b) {
  const double c = std::cos(a.yaw_rad);
  const double s = std::sin(a.yaw_rad);
  const double dx = b.x_m - a.x_m;
  const double dy = b.y_m - a.y_m;
  return {c * dx + s * dy, -s * dx + c * dy, wrap_angle(b.yaw_rad - a.yaw_rad)};
}

}  // namespace floorcue
