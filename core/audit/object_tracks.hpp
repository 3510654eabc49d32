#pragma once

// The audit's inner steps (core/audit/audit.cpp runs them): association of detections with
// mapped objects, their estimation, and the search for places the detections agree on.

#include <vector>

#include <Eigen/Core>

#include "core/audit/audit.hpp"
#include "core/audit/observations.hpp"
#include "core/audit/triangulation.hpp"
#include "core/localization/random.hpp"

namespace floorcue::audit_internal {

// One mapped object of a static class while its detections are being associated.
struct ObjectTrack {
  const Object* object = nullptr;
  int class_index = 0;
  Point2 mapped_m = Point2::Zero();
  Point2 estimate_m = Point2::Zero();
  Eigen::Vector2d half_m = Eigen::Vector2d::Zero();  // half sides of the mapped rectangle
  bool fixed = false;   // of a class that is part of the building (AuditConfig::fixed_classes)
  bool pinned = false;  // the estimate has a finding's evidence and certainty
  Triangulation tri;
  std::vector<int> rays;  // associated this round
};

// A finding's evidence (AuditConfig: min_frames, min_views, min_bearing_spread_rad).
[[nodiscard]] bool enough_evidence(const Evidence& e, const AuditConfig& c);

// Each ray goes to the object of its class whose current place lies nearest its line, within
// the gate (AuditConfig::association_gate_m, refine_gate_m once pinned), in front of the camera
// within range and not behind a wall; a pinned object only takes rays whose cone overlaps it.
void associate_rays(const Observations& obs, const OccupancyGrid& grid, const AuditConfig& c,
                    std::vector<ObjectTrack>& tracks);
// Triangulates every track from its rays and pins those with a finding's evidence.
void estimate_tracks(const Observations& obs, const OccupancyGrid& grid, const AuditConfig& c,
                     std::vector<ObjectTrack>& tracks);
// Two objects of a class pinned to one place are one object: the one mapped nearer keeps it.
void unpin_duplicates(std::vector<ObjectTrack>& tracks, const AuditConfig& c);

// Frames in which a camera had the object in view (the visibility rule of Sec. III-D for the
// camera's pose): its centre inside the field of view within visible_range_m, and at least two
// of its sample points (the centre alone for a point) in line of sight. And from how many
// views (0.5 m cells of the camera).
struct InView {
  int frames = 0;
  int views = 0;
};
[[nodiscard]] InView frames_in_view(const Observations& obs, const OccupancyGrid& grid, const Point2& at,
                                    const Eigen::Vector2d& half_m, const AuditConfig& c);
[[nodiscard]] int distinct_frames(const Observations& obs, const std::vector<int>& rays);

// Rays of `pool` that point at `p` (within the inlier residual), in range.
[[nodiscard]] std::vector<int> rays_through(const Observations& obs, const std::vector<int>& pool,
                                            const Point2& p, const AuditConfig& c);
// Whether the ray's cone overlaps the angular extent of the rectangle (half sides `half_m`)
// at `centre`, within range: the ray may be a detection of that object.
[[nodiscard]] bool cone_overlaps(const BearingRay& r, const Point2& centre, const Eigen::Vector2d& half_m,
                                 const AuditConfig& c);

// A place that detections of one class agree on, away from every pinned object of the class.
struct RayCluster {
  Triangulation tri;
  Evidence evidence;
};
// RANSAC over pairs of the rays `pool` of class `cls` (those no pinned object explains).
[[nodiscard]] std::vector<RayCluster> find_clusters(const Observations& obs, const OccupancyGrid& grid,
                                                    const std::vector<ObjectTrack>& tracks, int cls,
                                                    std::vector<int> pool, const AuditConfig& c, Rng& rng);

}  // namespace floorcue::audit_internal
