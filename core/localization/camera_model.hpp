#pragma once

#include "core/log/log_records.hpp"
#include "core/map/geometry.hpp"

namespace floorcue {

// The image cone of a detection (paper Sec. III-D, Fig. 4): the rays through the bbox's left
// and right columns, in the robot's base frame. With the spec's pinhole model the bearing of
// column u in the camera frame is atan2(cx - u, fx); the camera's planar pose in `base`
// rotates and offsets it. Rows do not matter for a planar bearing.
struct DetectionCone {
  Point2 apex_m = Point2::Zero();  // camera position in base
  double right_rad = 0.0;          // base-frame bearing of the right edge (column u_max)
  double width_rad = 0.0;          // >= 0; the left edge (column u_min) is right + width

  // The centre of the cone: the bisector of the two edge rays (the reference's midpoint of
  // the two unit rays), wrapped to (-pi, pi]. This is the detection's bearing b^ of Eq. (4).
  [[nodiscard]] double center_rad() const { return wrap_angle(right_rad + width_rad / 2.0); }
  // True when point p (base frame) lies inside the cone, seen from the apex.
  [[nodiscard]] bool contains(const Point2& p_m) const;
};

// The cone of `detection` seen by `camera`. A bbox given with u_min > u_max is read with the
// two columns swapped.
[[nodiscard]] DetectionCone detection_cone(const CameraInfo& camera, const Detection& detection);

}  // namespace floorcue
