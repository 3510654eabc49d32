#include "core/audit/audit.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include <Eigen/Dense>

#include "core/audit/observations.hpp"
#include "core/common/error.hpp"
#include "core/localization/random.hpp"

namespace floorcue {

namespace {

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

bool enough_evidence(const Evidence& e, const AuditConfig& c) {
  return e.frames >= c.min_frames && e.views >= c.min_views && e.bearing_spread_rad >= c.min_bearing_spread_rad;
}

bool cone_overlaps(const BearingRay& r, const Point2& centre, const Eigen::Vector2d& half_m, const AuditConfig& c);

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
      const double perp = std::max(
          0.0, std::abs(std::sin(bearing_residual_rad(r, t.estimate_m))) * (t.estimate_m - r.origin_m).norm() -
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

// Per ray of the track, the sample points of its rectangle (at the current estimate) that its
// camera sees past the walls: a camera sees only that part of an object standing by a wall.
std::vector<unsigned> visible_sample_points(const Observations& obs, const OccupancyGrid& grid, const ObjectTrack& t,
                                            const AuditConfig& c) {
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
    t.pinned = enough_evidence(evidence_of(obs, t.tri.inliers), c) && t.tri.max_sd_m() <= c.max_position_sd_m &&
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
      ObjectTrack& farther =
          (a.mapped_m - a.estimate_m).norm() > (b.mapped_m - b.estimate_m).norm() ? a : b;
      farther.pinned = false;
      farther.estimate_m = farther.mapped_m;
    }
  }
}

// Frames in which a camera had the object in view (the visibility rule of Sec. III-D for the
// camera's pose): its centre inside the field of view within visible_range_m, and at least two
// of its sample points (the centre alone for a point) in line of sight. And from how many
// views (0.5 m cells of the camera).
struct InView {
  int frames = 0;
  int views = 0;
};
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

double evidence_confidence(const Evidence& e, const AuditConfig& c) {
  return 1.0 - std::exp(-static_cast<double>(e.frames) / c.min_frames);
}

Rect rect_at(const Rect& like, const Point2& centre) {
  const double hw = like.width_m() / 2;
  const double hh = like.height_m() / 2;
  return {centre.x() - hw, centre.y() - hh, centre.x() + hw, centre.y() + hh};
}

// Rays of class `cls` that `pool` holds and that point at `p` (within the inlier residual).
std::vector<int> rays_through(const Observations& obs, const std::vector<int>& pool, const Point2& p,
                              const AuditConfig& c) {
  std::vector<int> out;
  for (int i : pool) {
    const BearingRay& r = obs.rays[static_cast<size_t>(i)];
    const double along = along_ray_m(r, p);
    if (along < c.min_range_m || along > c.max_range_m) continue;
    if (std::abs(bearing_residual_rad(r, p)) <= c.triangulation.inlier_sigmas * ray_sigma_rad(r, c.triangulation))
      out.push_back(i);
  }
  return out;
}

// Whether the ray's cone overlaps the angular extent of the rectangle (half sides `half_m`)
// at `centre`, within range: the ray may be a detection of that object.
bool cone_overlaps(const BearingRay& r, const Point2& centre, const Eigen::Vector2d& half_m, const AuditConfig& c) {
  const double along = along_ray_m(r, centre);
  if (along < c.min_range_m - half_m.norm() || along > c.max_range_m) return false;
  const AngularExtent e = angular_extent(r, centre, half_m);
  if (e.empty()) return true;
  const double m = r.width_rad / 2 + c.triangulation.inlier_sigmas * c.triangulation.bearing_sigma_rad;
  return e.hi_rad >= -m && e.lo_rad <= m;
}

// A place that detections of one class agree on, away from every pinned object of the class.
struct RayCluster {
  Triangulation tri;
  Evidence evidence;
};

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
      if (in_line_of_sight(grid, obs.rays[static_cast<size_t>(i)].origin_m, tri.position_m, c.occlusion_tolerance_m))
        support.push_back(i);
    }
    const Evidence e = evidence_of(obs, support);
    bool ok = enough_evidence(e, c) && tri.max_sd_m() <= c.max_position_sd_m &&
              e.frames >= c.min_detection_rate *
                              frames_in_view(obs, grid, tri.position_m, Eigen::Vector2d::Zero(), c).frames;
    for (const ObjectTrack& t : tracks) {
      const double d = (t.estimate_m - tri.position_m).norm();
      if (t.class_index == cls && t.pinned && d < c.refine_gate_m) ok = false;  // a mapped object's rays
      if (t.class_index != cls && d < c.refine_gate_m && distinct_frames(obs, t.rays) >= 3 * e.frames) ok = false;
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

Rect typical_rect(const Level& level, const std::string& class_name) {
  for (const Object& o : level.objects) {
    if (o.class_name == class_name && o.rect.normalized().valid()) return o.rect.normalized();
  }
  return {-0.25, -0.25, 0.25, 0.25};
}

bool is_fixed_class(const AuditConfig& c, const std::string& name) {
  return std::find(c.fixed_classes.begin(), c.fixed_classes.end(), name) != c.fixed_classes.end();
}

Finding moved_finding(const ObjectTrack& t, const Level& level, const Triangulation& tri, const Evidence& e,
                      const AuditConfig& c) {
  const Rect mapped = t.object->rect.normalized();
  const Eigen::Vector2d shift = tri.position_m - t.mapped_m;
  const double d2 = shift.dot(tri.covariance_m2.ldlt().solve(shift));
  Finding f;
  f.kind = FindingKind::kMoved;
  f.level_id = level.id;
  f.object_id = t.object->id;
  f.class_name = t.object->class_name;
  f.location_m = tri.position_m;
  f.mapped_rect = mapped;
  f.proposed_rect = rect_at(mapped, tri.position_m);
  f.covariance_m2 = tri.covariance_m2;
  f.evidence = e;
  f.confidence = (1.0 - std::exp(-d2 / 2)) * evidence_confidence(e, c);
  // Not significant: no finding (confidence 0 is dropped by the caller).
  if (shift.norm() < c.min_shift_m || d2 < c.moved_chi2 || t.fixed) f.confidence = 0.0;
  return f;
}

}  // namespace

const char* to_string(FindingKind kind) {
  switch (kind) {
    case FindingKind::kMoved:
      return "moved";
    case FindingKind::kMissing:
      return "missing";
    case FindingKind::kUnmapped:
      return "unmapped";
  }
  return "moved";
}

AuditResult audit_map(const SemanticMap& map, size_t level_index, const std::vector<AuditLog>& logs,
                      const AuditConfig& c) {
  if (level_index >= map.levels.size()) throw Error("the map has no level " + std::to_string(level_index));
  const Level& level = map.levels[level_index];
  const OccupancyGrid& grid = level.floor_plan.grid;
  if (grid.width_px() == 0) throw Error("level " + level.id + " has no floor plan loaded");
  AuditResult result;
  result.level = level_index;
  result.level_id = level.id;
  const Observations obs = collect_observations(map, level, logs, c, result.logs);

  std::vector<ObjectTrack> tracks;
  for (const Object& o : level.objects) {
    const int cls = map.class_index(o.class_name);
    if (cls < 0 || map.classes[static_cast<size_t>(cls)].dynamic || !o.rect.normalized().valid()) continue;
    ObjectTrack t;
    t.object = &o;
    t.class_index = cls;
    t.mapped_m = t.estimate_m = o.rect.normalized().center();
    t.half_m = {o.rect.normalized().width_m() / 2, o.rect.normalized().height_m() / 2};
    t.fixed = is_fixed_class(c, o.class_name);
    tracks.push_back(t);
  }
  // Alternate association and estimation (as EM would): a moved object's rays move its
  // estimate, and the narrower gate then takes back rays of neighbours of the same class.
  for (int round = 0; round < c.association_rounds; ++round) {
    associate_rays(obs, grid, c, tracks);
    estimate_tracks(obs, grid, c, tracks);
    unpin_duplicates(tracks, c);
  }
  associate_rays(obs, grid, c, tracks);

  // Rays no pinned object explains: its inliers, and rays whose cone overlaps its rectangle
  // (large objects seen in part give cones off their centre).
  std::vector<std::vector<int>> unexplained(map.classes.size());
  for (size_t i = 0; i < obs.rays.size(); ++i) {
    const BearingRay& r = obs.rays[i];
    bool explained = false;
    for (const ObjectTrack& t : tracks) {
      if (explained) break;
      if (!t.pinned || t.class_index != r.class_index) continue;
      explained = std::find(t.tri.inliers.begin(), t.tri.inliers.end(), static_cast<int>(i)) != t.tri.inliers.end() ||
                  (cone_overlaps(r, t.estimate_m, t.half_m, c) &&
                   in_line_of_sight(grid, r.origin_m, t.estimate_m, c.occlusion_tolerance_m + t.half_m.minCoeff()));
    }
    if (!explained) unexplained[static_cast<size_t>(r.class_index)].push_back(static_cast<int>(i));
  }
  // A cluster within the gate of a mapped object of its class that its rays did not pin down
  // (seen from where a wall hides its mapped place, say) is that object, moved; any other
  // cluster is an unmapped object.
  Rng rng(c.seed);
  std::vector<std::optional<RayCluster>> relocated(tracks.size());
  std::vector<Finding> unmapped;
  for (size_t cls = 0; cls < unexplained.size(); ++cls) {
    for (RayCluster& cluster : find_clusters(obs, grid, tracks, static_cast<int>(cls), unexplained[cls], c, rng)) {
      std::optional<size_t> owner;
      for (size_t k = 0; k < tracks.size(); ++k) {
        const ObjectTrack& t = tracks[k];
        const double d = (t.mapped_m - cluster.tri.position_m).norm();
        if (t.class_index != static_cast<int>(cls) || t.pinned || relocated[k] || d > c.association_gate_m ||
            t.fixed)
          continue;
        if (!owner || d < (tracks[*owner].mapped_m - cluster.tri.position_m).norm()) owner = k;
      }
      if (owner) {
        relocated[*owner] = std::move(cluster);
        continue;
      }
      Finding f;
      f.kind = FindingKind::kUnmapped;
      f.level_id = level.id;
      f.class_name = map.classes[cls].name;
      f.location_m = cluster.tri.position_m;
      f.proposed_rect = rect_at(typical_rect(level, f.class_name), cluster.tri.position_m);
      f.covariance_m2 = cluster.tri.covariance_m2;
      f.evidence = cluster.evidence;
      f.confidence = evidence_confidence(cluster.evidence, c);
      unmapped.push_back(f);
    }
  }

  for (size_t k = 0; k < tracks.size(); ++k) {
    const ObjectTrack& t = tracks[k];
    const InView in_view = frames_in_view(obs, grid, t.mapped_m, t.half_m, c);
    AuditedObject ao{t.object->id, t.object->class_name, t.object->rect.normalized(), distinct_frames(obs, t.rays),
                     in_view.frames, std::nullopt, 0.0};
    if (t.pinned || relocated[k]) {
      const Triangulation& tri = t.pinned ? t.tri : relocated[k]->tri;
      const Evidence e = t.pinned ? evidence_of(obs, t.tri.inliers) : relocated[k]->evidence;
      ao.estimate_m = tri.position_m;
      ao.sd_m = tri.max_sd_m();
      if (!t.pinned) ao.frames = e.frames;
      const Finding f = moved_finding(t, level, tri, e, c);
      if (f.confidence > 0.0) result.findings.push_back(f);
    } else if (ao.expected_frames >= c.min_expected_frames && in_view.views >= 2 * c.min_views &&
               ao.frames <= c.max_detected_fraction * ao.expected_frames) {
      Finding f;
      f.kind = FindingKind::kMissing;
      f.level_id = level.id;
      f.object_id = t.object->id;
      f.class_name = t.object->class_name;
      f.location_m = t.mapped_m;
      f.mapped_rect = ao.rect;
      f.evidence = evidence_of(obs, t.rays);
      f.evidence.expected_frames = ao.expected_frames;
      f.confidence = 1.0 - std::pow(1.0 - c.min_detection_rate, ao.expected_frames - ao.frames);
      result.findings.push_back(f);
    }
    result.objects.push_back(ao);
  }
  result.findings.insert(result.findings.end(), unmapped.begin(), unmapped.end());
  return result;
}

SemanticMap apply_findings(const SemanticMap& map, const AuditResult& result, double min_confidence) {
  SemanticMap out = map;
  Level& level = out.levels.at(result.level);
  std::set<int> remove;
  for (const Finding& f : result.findings) {
    if (f.confidence < min_confidence) continue;
    if (f.kind == FindingKind::kMoved) {
      if (Object* o = level.find_object(f.object_id); o != nullptr && f.proposed_rect) o->rect = *f.proposed_rect;
    } else if (f.kind == FindingKind::kMissing) {
      remove.insert(f.object_id);
    } else if (f.proposed_rect) {
      level.objects.push_back({out.next_object_id(), f.class_name, *f.proposed_rect});
    }
  }
  std::erase_if(level.objects, [&](const Object& o) { return remove.count(o.id) > 0; });
  out.sort_elements();
  return out;
}

}  // namespace floorcue
