#include <set>
#include <utility>

#include "core/audit/object_tracks.hpp"

namespace floorcue::audit_internal {

// RANSAC over pairs of the rays of one class that no pinned object explains. A cluster needs a
// finding's evidence and a certain place; it must be detected in at least min_detection_rate
// of the frames that had it in view (rays through one doorway cross there, but from most
// places that see the doorway nothing is detected in it); and no object of another class may
// stand there that explains many more rays (a class confusion).
std::vector<RayCluster> find_clusters(const Observations& obs, const OccupancyGrid& grid,
                                      const std::vector<ObjectTrack>& tracks, int cls, std::vector<int> pool,
                                      const AuditConfig& c, Rng& rng) {
  std::vector<RayCluster> out;
  int tries = 0;
  while (tries++ < 4 * c.max_unmapped_per_class && static_cast<int>(out.size()) < c.max_unmapped_per_class &&
         static_cast<int>(pool.size()) >= c.min_frames) {
    std::vector<int> best;
    Point2 best_p = Point2::Zero();
    for (int s = 0; s < c.ransac_samples; ++s) {
      const BearingRay& a = obs.rays[static_cast<size_t>(pool[rng.below(pool.size())])];
      const BearingRay& b = obs.rays[static_cast<size_t>(pool[rng.below(pool.size())])];
      Point2 p;
      if (a.frame == b.frame || !intersect_rays(a, b, 0.2, p)) continue;
      if (along_ray_m(a, p) > c.max_range_m || along_ray_m(b, p) > c.max_range_m) continue;
      std::vector<int> through = rays_through(obs, pool, p, c);
      if (distinct_frames(obs, through) > distinct_frames(obs, best)) {
        best = std::move(through);
        best_p = p;
      }
    }
    if (distinct_frames(obs, best) < c.min_frames) break;
    const Triangulation tri = triangulate(obs.rays, best, best_p, Eigen::Vector2d::Zero(), c.triangulation);
    std::vector<int> support;
    for (int i : rays_through(obs, pool, tri.position_m, c)) {
      if (in_line_of_sight(grid, obs.rays[static_cast<size_t>(i)].origin_m, tri.position_m,
                           c.occlusion_tolerance_m))
        support.push_back(i);
    }
    const Evidence e = evidence_of(obs, support);
    bool ok = enough_evidence(e, c) && tri.max_sd_m() <= c.max_position_sd_m &&
              e.frames >= c.min_detection_rate *
                              frames_in_view(obs, grid, tri.position_m, Eigen::Vector2d::Zero(), c).frames;
    for (const ObjectTrack& t : tracks) {
      const double d = (t.estimate_m - tri.position_m).norm();
      if (t.class_index == cls && t.pinned && d < c.refine_gate_m) ok = false;  // a mapped object's rays
      if (t.class_index != cls && d < c.refine_gate_m && distinct_frames(obs, t.rays) >= 3 * e.frames)
        ok = false;
    }
    // The rays used are spent either way, so that the loop ends.
    std::vector<int> rest;
    const std::set<int> used(best.begin(), best.end());
    const std::set<int> used2(support.begin(), support.end());
    for (int i : pool) {
      if (used.count(i) == 0 && used2.count(i) == 0) rest.push_back(i);
    }
    pool = std::move(rest);
    if (ok) out.push_back({tri, e});
  }
  return out;
}

}  // namespace floorcue::audit_internal
