#include "core/localization/motion_model.hpp"

#include <algorithm>
#include <cmath>

namespace floorcue {

Pose2 OmniMotionModel::sample(const Pose2& start, const Pose2& u, Rng& rng) const {
  const double forward = u.x_m + rng.normal() * config_.sigma_forward * std::abs(u.x_m);
  const double side = u.y_m + rng.normal() * config_.sigma_side * std::abs(u.y_m);
  const double rotation = u.yaw_rad + rng.normal() * config_.sigma_yaw * std::abs(u.yaw_rad);
  return compose(start, {forward, side, rotation});
}

Pose2 DiffDriveMotionModel::sample(const Pose2& start, const Pose2& u, Rng& rng) const {
  const double trans = std::hypot(u.x_m, u.y_m);
  // Below a millimetre the heading of the translation is meaningless: a pure rotation.
  const double rot1 = trans < 1e-3 ? 0.0 : std::atan2(u.y_m, u.x_m);
  const double rot2 = wrap_angle(u.yaw_rad - rot1);
  // Driving backwards is not a turn by pi followed by forward motion (AMCL's correction).
  const double rot1_n = std::min(std::abs(wrap_angle(rot1)), std::abs(wrap_angle(rot1 - std::numbers::pi)));
  const double rot2_n = std::min(std::abs(wrap_angle(rot2)), std::abs(wrap_angle(rot2 - std::numbers::pi)));
  const DiffDriveMotionConfig& a = config_;
  const double rot1_hat = rot1 + rng.normal() * std::sqrt(a.alpha1 * rot1_n * rot1_n + a.alpha2 * trans * trans);
  const double trans_hat =
      trans + rng.normal() * std::sqrt(a.alpha3 * trans * trans + a.alpha4 * (rot1_n * rot1_n + rot2_n * rot2_n));
  const double rot2_hat = rot2 + rng.normal() * std::sqrt(a.alpha1 * rot2_n * rot2_n + a.alpha2 * trans * trans);
  const double heading = start.yaw_rad + rot1_hat;
  return {start.x_m + trans_hat * std::cos(heading), start.y_m + trans_hat * std::sin(heading),
          wrap_angle(start.yaw_rad + rot1_hat + rot2_hat)};
}

}  // namespace floorcue
