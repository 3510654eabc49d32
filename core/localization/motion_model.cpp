#include "core/localization/motion_model.hpp"

#include <algorithm>
#include <cmath>

namespace floorcue {

namespace {

bool standing_still(const Pose2& u) { return u.x_m == 0.0 && u.y_m == 0.0 && u.yaw_rad == 0.0; }

// sqrt(a + floor^2): a proportional variance with the floor's added.
double with_floor(double variance, double floor_std) { return std::sqrt(variance + floor_std * floor_std); }

}  // namespace

Pose2 OmniMotionModel::sample(const Pose2& start, const Pose2& u, Rng& rng) const {
  if (standing_still(u)) return start;
  const OmniMotionConfig& a = config_;
  const double t = std::hypot(u.x_m, u.y_m);
  const double r = u.yaw_rad;  // wrapped: between() wraps the yaw difference
  // The direction of travel in the start frame; below a millimetre it is meaningless and the
  // robot's heading stands in (a turn in place still gets its along/strafe noise).
  const double bearing = t < 1e-3 ? 0.0 : std::atan2(u.y_m, u.x_m);
  const double sd_rot = with_floor(a.alpha1 * r * r + a.alpha2 * t * t, a.floor.rotation_rad);
  const double sd_along = with_floor(a.alpha3 * t * t + a.alpha4 * r * r, a.floor.translation_m);
  const double sd_strafe = with_floor(a.alpha5 * t * t + a.alpha4 * r * r, a.floor.translation_m);
  const double along = t + rng.normal() * sd_along;
  const double strafe = rng.normal() * sd_strafe;
  const double rotation = r + rng.normal() * sd_rot;
  const double c = std::cos(bearing), s = std::sin(bearing);
  return compose(start, {along * c - strafe * s, along * s + strafe * c, rotation});
}

Pose2 PaperOmniMotionModel::sample(const Pose2& start, const Pose2& u, Rng& rng) const {
  if (standing_still(u)) return start;
  const PaperOmniMotionConfig& c = config_;
  const double fx = c.sigma_forward * u.x_m, fy = c.sigma_side * u.y_m, fr = c.sigma_yaw * u.yaw_rad;
  const double forward = u.x_m + rng.normal() * with_floor(fx * fx, c.floor.translation_m);
  const double side = u.y_m + rng.normal() * with_floor(fy * fy, c.floor.translation_m);
  const double rotation = u.yaw_rad + rng.normal() * with_floor(fr * fr, c.floor.rotation_rad);
  return compose(start, {forward, side, rotation});
}

Pose2 DiffDriveMotionModel::sample(const Pose2& start, const Pose2& u, Rng& rng) const {
  if (standing_still(u)) return start;
  const double trans = std::hypot(u.x_m, u.y_m);
  // Below a millimetre the heading of the translation is meaningless: a pure rotation.
  const double rot1 = trans < 1e-3 ? 0.0 : std::atan2(u.y_m, u.x_m);
  const double rot2 = wrap_angle(u.yaw_rad - rot1);
  // Driving backwards is not a turn by pi followed by forward motion (AMCL's correction).
  const double rot1_n = std::min(std::abs(wrap_angle(rot1)), std::abs(wrap_angle(rot1 - std::numbers::pi)));
  const double rot2_n = std::min(std::abs(wrap_angle(rot2)), std::abs(wrap_angle(rot2 - std::numbers::pi)));
  const DiffDriveMotionConfig& a = config_;
  const double rf = a.floor.rotation_rad, tf = a.floor.translation_m;
  const double rot1_hat = rot1 + rng.normal() * with_floor(a.alpha1 * rot1_n * rot1_n + a.alpha2 * trans * trans, rf);
  const double trans_hat =
      trans + rng.normal() * with_floor(a.alpha3 * trans * trans + a.alpha4 * (rot1_n * rot1_n + rot2_n * rot2_n), tf);
  const double rot2_hat = rot2 + rng.normal() * with_floor(a.alpha1 * rot2_n * rot2_n + a.alpha2 * trans * trans, rf);
  const double heading = start.yaw_rad + rot1_hat;
  return {start.x_m + trans_hat * std::cos(heading), start.y_m + trans_hat * std::sin(heading),
          wrap_angle(start.yaw_rad + rot1_hat + rot2_hat)};
}

}  // namespace floorcue
