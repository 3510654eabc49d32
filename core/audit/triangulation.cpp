#include "core/audit/triangulation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "core/common/pose2.hpp"

namespace floorcue {

Point2 BearingRay::direction() const { return {std::cos(angle_rad), std::sin(angle_rad)}; }

double bearing_residual_rad(const BearingRay& ray, const Point2& p) {
  const Point2 d = p - ray.origin_m;
  return wrap_angle(std::atan2(d.y(), d.x()) - ray.angle_rad);
}

double along_ray_m(const BearingRay& ray, const Point2& p) { return (p - ray.origin_m).dot(ray.direction()); }

double Triangulation::max_sd_m() const {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(covariance_m2);
  return std::sqrt(std::max(0.0, eig.eigenvalues().maxCoeff()));
}

AngularExtent angular_extent(const BearingRay& ray, const Point2& centre, const Eigen::Vector2d& half_m) {
  return angular_extent(ray, centre, half_m, kAllSamplePoints);
}

AngularExtent angular_extent(const BearingRay& ray, const Point2& centre, const Eigen::Vector2d& half_m,
                             unsigned visible) {
  if (std::abs(centre.x() - ray.origin_m.x()) < half_m.x() &&
      std::abs(centre.y() - ray.origin_m.y()) < half_m.y())
    return {1.0, -1.0};
  // Relative to the direction of the centre, so that no corner's angle wraps around.
  const Point2 dc = centre - ray.origin_m;
  const double towards = std::atan2(dc.y(), dc.x());
  AngularExtent e{0.0, 0.0};
  if (half_m.x() > 0.0 || half_m.y() > 0.0) {
    e = {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    if ((visible & kAllSamplePoints) == 0) visible = kAllSamplePoints;
    for (int k = 0; k < 9; ++k) {
      if ((visible >> k & 1U) == 0) continue;
      {
        const Point2 d = dc + Point2((k / 3 - 1) * half_m.x(), (k % 3 - 1) * half_m.y());
        const double a = wrap_angle(std::atan2(d.y(), d.x()) - towards);
        e.lo_rad = std::min(e.lo_rad, a);
        e.hi_rad = std::max(e.hi_rad, a);
      }
    }
  }
  const double offset = wrap_angle(towards - ray.angle_rad);
  return {e.lo_rad + offset, e.hi_rad + offset};
}

double ray_sigma_rad(const BearingRay& ray, const TriangulationConfig& config) {
  const double w = config.width_sigma_share * ray.width_rad;
  return std::sqrt(config.bearing_sigma_rad * config.bearing_sigma_rad + w * w);
}

Triangulation triangulate(const std::vector<BearingRay>& rays, const std::vector<int>& use,
                          const Point2& start, const Eigen::Vector2d& half_m,
                          const TriangulationConfig& config, const std::vector<unsigned>& visible) {
  const double c = config.cauchy_scale;
  const double prior_info = 1.0 / (config.prior_sigma_m * config.prior_sigma_m);
  constexpr double kStep = 1e-4;  // m, for the residuals' derivatives (central differences)
  Point2 p = start;
  Eigen::Matrix2d h = Eigen::Matrix2d::Identity() * prior_info;
  unsigned mask = kAllSamplePoints;
  const auto residual = [&](const BearingRay& r, const Point2& q, double sigma, bool& ok) {
    const AngularExtent e = angular_extent(r, q, half_m, mask);
    ok = ok && !e.empty();
    return e.bisector_rad() / sigma;
  };
  for (int it = 0; it < config.iterations; ++it) {
    h = Eigen::Matrix2d::Identity() * prior_info;
    Eigen::Vector2d g = prior_info * (p - start);
    for (size_t u = 0; u < use.size(); ++u) {
      const BearingRay& r = rays[static_cast<size_t>(use[u])];
      mask = visible.empty() ? kAllSamplePoints : visible[u];
      if (along_ray_m(r, p) <= 0.0) continue;
      const double sigma = ray_sigma_rad(r, config);
      bool ok = true;
      const double res = residual(r, p, sigma, ok);
      const Eigen::Vector2d j(
          (residual(r, p + Point2(kStep, 0.0), sigma, ok) - residual(r, p - Point2(kStep, 0.0), sigma, ok)) /
              (2 * kStep),
          (residual(r, p + Point2(0.0, kStep), sigma, ok) - residual(r, p - Point2(0.0, kStep), sigma, ok)) /
              (2 * kStep));
      if (!ok) continue;
      const double w = 1.0 / (1.0 + (res / c) * (res / c));  // Cauchy IRLS weight
      h += w * j * j.transpose();
      g += w * j * res;
    }
    const Eigen::Vector2d step = -h.ldlt().solve(g);
    // A step longer than half a metre is cut: the residuals are far from linear there.
    const double n = step.norm();
    p += n > 0.5 ? Eigen::Vector2d(step * (0.5 / n)) : step;
    if (n < 1e-5) break;
  }
  Triangulation out;
  out.position_m = p;
  out.covariance_m2 = h.inverse();
  for (size_t u = 0; u < use.size(); ++u) {
    const int i = use[u];
    const BearingRay& r = rays[static_cast<size_t>(i)];
    const AngularExtent e = angular_extent(r, p, half_m, visible.empty() ? kAllSamplePoints : visible[u]);
    if (along_ray_m(r, p) > 0.0 && !e.empty() &&
        std::abs(e.bisector_rad()) <= config.inlier_sigmas * ray_sigma_rad(r, config)) {
      out.inliers.push_back(i);
    }
  }
  return out;
}

bool intersect_rays(const BearingRay& a, const BearingRay& b, double min_angle_rad, Point2& out) {
  const Point2 da = a.direction();
  const Point2 db = b.direction();
  const double cross = da.x() * db.y() - da.y() * db.x();
  if (std::abs(cross) < std::sin(min_angle_rad)) return false;
  const Point2 w = b.origin_m - a.origin_m;
  const double ta = (w.x() * db.y() - w.y() * db.x()) / cross;
  const double tb = (w.x() * da.y() - w.y() * da.x()) / cross;
  if (ta <= 0.0 || tb <= 0.0) return false;
  out = a.origin_m + ta * da;
  return true;
}

}  // namespace floorcue
