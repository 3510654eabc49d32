#include "core/audit/triangulation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/localization/random.hpp"

namespace floorcue {
namespace {

BearingRay ray_towards(const Point2& from, const Point2& to, double noise_rad, int frame) {
  const Point2 d = to - from;
  BearingRay r;
  r.origin_m = from;
  r.angle_rad = std::atan2(d.y(), d.x()) + noise_rad;
  r.width_rad = 0.05;
  r.frame = frame;
  return r;
}

// Rays with noise from many places along a corridor: the estimate lands on the target and its
// covariance is longest along the corridor, where the rays are nearly parallel.
TEST(Triangulate, RecoversAPointSeenFromACorridor) {
  Rng rng(3);
  const Point2 target(16.3, 6.3);
  std::vector<BearingRay> rays;
  std::vector<int> use;
  for (int i = 0; i < 200; ++i) {
    const Point2 from(rng.uniform(9.0, 15.5), rng.uniform(5.5, 7.0));
    rays.push_back(ray_towards(from, target, rng.normal(0.0, 0.02), i));
    use.push_back(i);
  }
  const Triangulation t = triangulate(rays, use, {15.0, 6.0}, Eigen::Vector2d::Zero(), TriangulationConfig{});
  EXPECT_LT((t.position_m - target).norm(), 0.1);
  EXPECT_GT(t.covariance_m2(0, 0), t.covariance_m2(1, 1));
  EXPECT_GT(t.inliers.size(), 190U);
}

// A third of the rays point elsewhere (confused classes, false detections): the Cauchy loss
// keeps the estimate on the object and leaves them out of the inliers.
TEST(Triangulate, IgnoresOutliers) {
  Rng rng(4);
  const Point2 target(3.0, 2.0);
  std::vector<BearingRay> rays;
  std::vector<int> use;
  for (int i = 0; i < 90; ++i) {
    const double a = rng.uniform(-3.0, 3.0);
    const Point2 from = target + 3.0 * Point2(std::cos(a), std::sin(a));
    const bool outlier = i % 3 == 0;
    rays.push_back(ray_towards(from, outlier ? Point2(rng.uniform(0, 6), rng.uniform(0, 4)) : target,
                               rng.normal(0.0, 0.01), i));
    use.push_back(i);
  }
  const Triangulation t = triangulate(rays, use, {2.0, 2.5}, Eigen::Vector2d::Zero(), TriangulationConfig{});
  EXPECT_LT((t.position_m - target).norm(), 0.05);
  EXPECT_LT(t.inliers.size(), 75U);
  EXPECT_LT(t.max_sd_m(), 0.05);
}

// A large object seen from one side: its cones point at the middle of what is seen, which the
// rectangle model accounts for.
TEST(Triangulate, LargeObjectsAreCentredByTheirAngularExtent) {
  const Point2 centre(5.0, 5.0);
  const Eigen::Vector2d half(1.1, 0.05);  // a whiteboard on a wall
  std::vector<BearingRay> rays;
  std::vector<int> use;
  for (int i = 0; i < 20; ++i) {
    BearingRay r;
    r.origin_m = Point2(2.0 + 0.3 * i, 2.0);
    const AngularExtent e = angular_extent(r, centre, half);  // relative to angle 0
    r.angle_rad = e.bisector_rad();
    r.width_rad = e.hi_rad - e.lo_rad;
    r.frame = i;
    rays.push_back(r);
    use.push_back(i);
  }
  const Triangulation t = triangulate(rays, use, {5.5, 4.5}, half, TriangulationConfig{});
  // Noise-free rays; what is left is the weak prior's pull towards the start, 0.7 m away.
  EXPECT_LT((t.position_m - centre).norm(), 0.03);
  // The centre's bearing instead of the bisector would be off by more.
  const Triangulation as_point =
      triangulate(rays, use, {5.5, 4.5}, Eigen::Vector2d::Zero(), TriangulationConfig{});
  EXPECT_GT((as_point.position_m - centre).norm(), 0.1);
}

TEST(IntersectRays, CrossInFrontOnly) {
  BearingRay a;
  a.angle_rad = 0.0;
  BearingRay b;
  b.origin_m = {2.0, -2.0};
  b.angle_rad = std::acos(-1.0) / 2;
  Point2 p;
  ASSERT_TRUE(intersect_rays(a, b, 0.1, p));
  EXPECT_NEAR(p.x(), 2.0, 1e-12);
  EXPECT_NEAR(p.y(), 0.0, 1e-12);
  b.angle_rad = -b.angle_rad;
  EXPECT_FALSE(intersect_rays(a, b, 0.1, p));
}

}  // namespace
}  // namespace floorcue
