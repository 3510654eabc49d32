#pragma once

#include <vector>

#include <Eigen/Core>

#include "core/audit/audit_config.hpp"
#include "core/map/geometry.hpp"

namespace floorcue {

// One detection seen from the map: a ray from the camera along the centre of its cone
// (core/localization/camera_model.hpp; paper Sec. III-D, Fig. 4).
struct BearingRay {
  Point2 origin_m = Point2::Zero();  // the camera in the map
  double angle_rad = 0.0;            // the cone centre's bearing in the map frame
  double width_rad = 0.0;            // the cone's width
  int class_index = 0;
  int frame = 0;  // index of the frame (log, time) it was seen in
  [[nodiscard]] Point2 direction() const;
};

// Signed angle from the ray to the direction from its origin to `p` (wrapped to (-pi, pi]).
[[nodiscard]] double bearing_residual_rad(const BearingRay& ray, const Point2& p);
// Distance from the ray's origin to `p` along the ray (negative behind it).
[[nodiscard]] double along_ray_m(const BearingRay& ray, const Point2& p);

// The angular extent, relative to the ray and seen from its origin, of the axis-aligned
// rectangle of half sides `half_m` centred at `centre` (a point for half_m = 0). A detection's
// cone spans the part of the object in view, so its centre is the bisector (lo + hi) / 2 of
// this extent, not the bearing of the object's centre: the difference is what biases a
// triangulation of large objects seen from the side. Empty (lo > hi) when the origin lies
// inside the rectangle.
struct AngularExtent {
  double lo_rad = 0.0;
  double hi_rad = 0.0;
  [[nodiscard]] double bisector_rad() const { return (lo_rad + hi_rad) / 2; }
  [[nodiscard]] bool empty() const { return lo_rad > hi_rad; }
};
[[nodiscard]] AngularExtent angular_extent(const BearingRay& ray, const Point2& centre,
                                           const Eigen::Vector2d& half_m);
// The same over the points of a 3 x 3 grid on the rectangle (corners, side midpoints, centre;
// bit 3 i + j is x offset i - 1, y offset j - 1 in half sides) that `visible` has set: what a
// camera sees of an object partly hidden by a wall. visible = 0 or kAllSamplePoints: the corners.
inline constexpr unsigned kAllSamplePoints = 0x1FF;
[[nodiscard]] AngularExtent angular_extent(const BearingRay& ray, const Point2& centre,
                                           const Eigen::Vector2d& half_m, unsigned visible);

// The angular noise of one ray's cone centre: config's sigma, and a share of the cone's width
// (a partly hidden object's cone centre misses the object's bisector by up to half of it).
[[nodiscard]] double ray_sigma_rad(const BearingRay& ray, const TriangulationConfig& config);

struct Triangulation {
  Point2 position_m = Point2::Zero();
  // The inverse of the robust least-squares Hessian at the solution (IRLS weights, prior
  // included): the estimate's covariance in m^2.
  Eigen::Matrix2d covariance_m2 = Eigen::Matrix2d::Identity();
  std::vector<int> inliers;  // indices into the rays given, residual <= inlier_sigmas
  [[nodiscard]] double max_sd_m() const;
};

// The centre of an object of half sides `half_m` that the rays `use` (indices into `rays`)
// agree on: Gauss-Newton with Cauchy weights (iteratively reweighted least squares) on the
// residuals ray - bisector of the object's angular extent (in units of ray_sigma_rad), started
// at `start` and pulled weakly towards it by a Gaussian prior of config.prior_sigma_m. Rays
// from inside the object, or that point away from it, get no weight.
// `visible` (empty, or one entry per entry of `use`) says which sample points of the object
// each ray's camera sees (angular_extent).
[[nodiscard]] Triangulation triangulate(const std::vector<BearingRay>& rays, const std::vector<int>& use,
                                        const Point2& start, const Eigen::Vector2d& half_m,
                                        const TriangulationConfig& config,
                                        const std::vector<unsigned>& visible = {});

// Where the lines of two rays cross, when they do in front of both and are not within
// `min_angle_rad` of parallel.
[[nodiscard]] bool intersect_rays(const BearingRay& a, const BearingRay& b, double min_angle_rad,
                                  Point2& out);

}  // namespace floorcue
