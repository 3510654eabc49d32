#include "core/audit/object_tracks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

namespace floorcue::audit_internal {

namespace {

// Per ray of the track, the sample points of its rectangle (at the current estimate) that its
// camera sees past the walls: a camera sees only that part of an object standing by a wall.
std::vector<unsigned> visible_sample_points(const Observations& obs, const OccupancyGrid& grid,
                                            const ObjectTrack& t, const AuditConfig& c) {
  std::vector<unsigned> out;
  out.reserve(t.rays.size());
  for (int i : t.rays) {
    const Point2& eye = obs.rays[static_cast<size_t>(i)].origin_m;
    unsigned mask = 0;
    for (int k = 0; k < 9; ++k) {
      const Point2 p = t.estimate_m + Point2((k / 3 - 1) * t.half_m.x(), (k % 3 - 1) * t.half_m.y());
      if (in_line_of_sight(grid, eye, p, c.sample_point_tolerance_m)) mask |= 1U << k;
    }
    out.push_back(mask);
  }
  return out;
}

}  // namespace

bool enough_evidence(const Evidence& e, const AuditConfig& c) {
  return e.frames >= c.min_frames && e.views >= c.min_views &&
         e.bearing_spread_rad >= c.min_bearing_spread_rad;
}

// Each ray goes to the object of its class whose current place lies nearest to its line,
// within the gate, in front of the camera within range and not behind a wall (Sec. III-D's
// rule: a ray does not see through an occupied cell).
void associate_rays(const Observations& obs, const OccupancyGrid& grid, const AuditConfig& c,
                    std::vector<ObjectTrack>& tracks) {
  for (ObjectTrack& t : tracks) t.rays.clear();
  for (size_t i = 0; i < obs.rays.size(); ++i) {
    const BearingRay& r = obs.rays[i];
    ObjectTrack* best = nullptr;
    double best_d = std::numeric_limits<double>::infinity();
    for (ObjectTrack& t : tracks) {
      if (t.class_index != r.class_index) continue;
      const double along = along_ray_m(r, t.estimate_m);
      if (along < c.min_range_m || along > c.max_range_m) continue;
      const double perp = std::max(0.0, std::abs(std::sin(bearing_residual_rad(r, t.estimate_m))) *
                                                (t.estimate_m - r.origin_m).norm() -
                                            t.half_m.norm());
      const double gate = t.pinned ? c.refine_gate_m : c.association_gate_m;
      if (perp > gate || perp >= best_d) continue;
      // Once pinned, a large object takes only the rays whose cone overlaps it: its gate would
      // otherwise take in a neighbour of the class, and the two cross in front of both.
      if (t.pinned && !cone_overlaps(r, t.estimate_m, t.half_m, c)) continue;
      if (!in_line_of_sight(grid, r.origin_m, t.estimate_m, c.occlusion_tolerance_m)) continue;
      best = &t;
      best_d = perp;
    }
    if (best != nullptr) best->rays.push_back(static_cast<int>(i));
  }
}

void estimate_tracks(const Observations& obs, const OccupancyGrid& grid, const AuditConfig& c,
                     std::vector<ObjectTrack>& tracks) {
  for (ObjectTrack& t : tracks) {
    t.pinned = false;
    if (static_cast<int>(t.rays.size()) < 3) {
      t.estimate_m = t.mapped_m;
      continue;
    }
    t.tri = triangulate(obs.rays, t.rays, t.mapped_m, t.half_m, c.triangulation,
                        visible_sample_points(obs, grid, t, c));
    // Farther than the gate from its mapped place the object would have been associated
    // with none of these rays: it is another object of the class, seen along the same line.
    t.pinned = enough_evidence(evidence_of(obs, t.tri.inliers), c) &&
               t.tri.max_sd_m() <= c.max_position_sd_m &&
               (t.tri.position_m - t.mapped_m).norm() <= c.association_gate_m;
    t.estimate_m = t.pinned && !t.fixed ? t.tri.position_m : t.mapped_m;
  }
}

// Two objects of a class pinned to one place are one object seen: it is the one mapped nearer
// (the other is then free to be found elsewhere, or missing).
void unpin_duplicates(std::vector<ObjectTrack>& tracks, const AuditConfig& c) {
  for (ObjectTrack& a : tracks) {
    for (ObjectTrack& b : tracks) {
      if (&a == &b || !a.pinned || !b.pinned || a.class_index != b.class_index) continue;
      if ((a.estimate_m - b.estimate_m).norm() > c.refine_gate_m) continue;
      ObjectTrack& farther = (a.mapped_m - a.estimate_m).norm() > (b.mapped_m - b.estimate_m).norm() ? a : b;
      farther.pinned = false;
      farther.estimate_m = farther.mapped_m;
    }
  }
}

InView frames_in_view(const Observations& obs, const OccupancyGrid& grid, const Point2& at,
                      const Eigen::Vector2d& half_m, const AuditConfig& c) {
  InView out;
  std::set<std::pair<long, long>> views;
  constexpr double kMargin = 0.05;  // rad: a centre at the image edge shows half the object
  const bool point = half_m.x() <= 0.0 && half_m.y() <= 0.0;
  for (const AuditFrame& f : obs.frames) {
    for (const CameraView& cam : f.cameras) {
      const Point2 eye(cam.pose_m.x_m, cam.pose_m.y_m);
      const Point2 d = at - eye;
      const double dist = d.norm();
      if (dist < c.min_range_m || dist > c.visible_range_m) continue;
      const double b = wrap_angle(std::atan2(d.y(), d.x()) - cam.pose_m.yaw_rad);
      if (b > cam.left_rad - kMargin || b < cam.right_rad + kMargin) continue;
      int seen = 0;
      if (point) {
        seen = in_line_of_sight(grid, eye, at, c.occlusion_tolerance_m) ? 2 : 0;
      } else {
        for (int k = 0; k < 9 && seen < 2; ++k) {
          const Point2 p = at + Point2((k / 3 - 1) * half_m.x(), (k % 3 - 1) * half_m.y());
          if (in_line_of_sight(grid, eye, p, c.sample_point_tolerance_m)) ++seen;
        }
      }
      if (seen < 2) continue;
      ++out.frames;
      views.emplace(std::lround(std::floor(eye.x() / 0.5)), std::lround(std::floor(eye.y() / 0.5)));
      break;
    }
  }
  out.views = static_cast<int>(views.size());
  return out;
}

int distinct_frames(const Observations& obs, const std::vector<int>& rays) {
  std::set<int> frames;
  for (int i : rays) frames.insert(obs.rays[static_cast<size_t>(i)].frame);
  return static_cast<int>(frames.size());
}

// Rays of class `cls` that `pool` holds and that point at `p` (within the inlier residual).
std::vector<int> rays_through(const Observations& obs, const std::vector<int>& pool, const Point2& p,
                              const AuditConfig& c) {
  std::vector<int> out;
  for (int i : pool) {
    const BearingRay& r = obs.rays[static_cast<size_t>(i)];
    const double along = along_ray_m(r, p);
    if (along < c.min_range_m || along > c.max_range_m) continue;
    if (std::abs(bearing_residual_rad(r, p)) <=
        c.triangulation.inlier_sigmas * ray_sigma_rad(r, c.triangulation))
      out.push_back(i);
  }
  return out;
}

// Whether the ray's cone overlaps the angular extent of the rectangle (half sides `half_m`)
// at `centre`, within range: the ray may be a detection of that object.
bool cone_overlaps(const BearingRay& r, const Point2& centre, const Eigen::Vector2d& half_m,
                   const AuditConfig& c) {
  const double along = along_ray_m(r, centre);
  if (along < c.min_range_m - half_m.norm() || along > c.max_range_m) return false;
  const AngularExtent e = angular_extent(r, centre, half_m);
  if (e.empty()) return true;
  const double m = r.width_rad / 2 + c.triangulation.inlier_sigmas * c.triangulation.bearing_sigma_rad;
  return e.hi_rad >= -m && e.lo_rad <= m;
}

}  // namespace floorcue::audit_internal
