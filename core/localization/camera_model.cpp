#include "core/localization/camera_model.hpp"

#include <algorithm>
#include <cmath>

namespace floorcue {

bool DetectionCone::contains(const Point2& p_m) const {
  const Point2 d = p_m - apex_m;
  const double from_right = wrap_angle(std::atan2(d.y(), d.x()) - right_rad);
  return from_right >= 0.0 && from_right <= width_rad;
}

DetectionCone detection_cone(const CameraInfo& camera, const Detection& detection) {
  const double u_left = std::min(detection.bbox_px[0], detection.bbox_px[2]);
  const double u_right = std::max(detection.bbox_px[0], detection.bbox_px[2]);
  DetectionCone cone;
  cone.apex_m = Point2(camera.pose.x_m, camera.pose.y_m);
  const double left = camera.column_bearing_rad(u_left);    // larger: positive is to the left
  const double right = camera.column_bearing_rad(u_right);
  cone.right_rad = wrap_angle(camera.pose.yaw_rad + right);
  cone.width_rad = left - right;  // in [0, pi): both lie in (-pi/2, pi/2) for fx > 0
  return cone;
}

}  // namespace floorcue
