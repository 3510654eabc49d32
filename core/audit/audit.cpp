#include "core/audit/audit.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include <Eigen/Dense>

#include "core/audit/object_tracks.hpp"
#include "core/audit/observations.hpp"
#include "core/common/error.hpp"
#include "core/localization/random.hpp"

namespace floorcue {

namespace {

using audit_internal::associate_rays;
using audit_internal::cone_overlaps;
using audit_internal::distinct_frames;
using audit_internal::estimate_tracks;
using audit_internal::find_clusters;
using audit_internal::frames_in_view;
using audit_internal::InView;
using audit_internal::ObjectTrack;
using audit_internal::RayCluster;
using audit_internal::unpin_duplicates;

double evidence_confidence(const Evidence& e, const AuditConfig& c) {
  return 1.0 - std::exp(-static_cast<double>(e.frames) / c.min_frames);
}

Rect rect_at(const Rect& like, const Point2& centre) {
  const double hw = like.width_m() / 2;
  const double hh = like.height_m() / 2;
  return {centre.x() - hw, centre.y() - hh, centre.x() + hw, centre.y() + hh};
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

// A finding about the mapped object `o` of `level`.
Finding finding_about(FindingKind kind, const Level& level, const Object& o) {
  Finding f;
  f.kind = kind;
  f.level_id = level.id;
  f.object_id = o.id;
  f.class_name = o.class_name;
  return f;
}

Finding moved_finding(const ObjectTrack& t, const Level& level, const Triangulation& tri, const Evidence& e,
                      const AuditConfig& c) {
  const Rect mapped = t.object->rect.normalized();
  const Eigen::Vector2d shift = tri.position_m - t.mapped_m;
  const double d2 = shift.dot(tri.covariance_m2.ldlt().solve(shift));
  Finding f = finding_about(FindingKind::kMoved, level, *t.object);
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
      explained =
          std::find(t.tri.inliers.begin(), t.tri.inliers.end(), static_cast<int>(i)) != t.tri.inliers.end() ||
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
    for (RayCluster& cluster :
         find_clusters(obs, grid, tracks, static_cast<int>(cls), unexplained[cls], c, rng)) {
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
    AuditedObject ao{t.object->id,
                     t.object->class_name,
                     t.object->rect.normalized(),
                     distinct_frames(obs, t.rays),
                     in_view.frames,
                     std::nullopt,
                     0.0};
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
      Finding f = finding_about(FindingKind::kMissing, level, *t.object);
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
      if (Object* o = level.find_object(f.object_id); o != nullptr && f.proposed_rect)
        o->rect = *f.proposed_rect;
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
