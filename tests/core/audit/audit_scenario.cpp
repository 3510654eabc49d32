#include "tests/core/audit/audit_scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>
#include <variant>

#include "core/audit/observations.hpp"
#include "core/common/overloaded.hpp"
#include "core/log/log_writer.hpp"
#include "core/map/native_format.hpp"
#include "core/sim/simulator.hpp"
#include "core/sim/world.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue::test {

namespace {

double scenario_median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

const Object* object_with_id(const SemanticMap& map, int id) { return map.levels[0].find_object(id); }

// Distance from `p` to the rectangle (0 inside). A proposal on the part of an object that the
// cameras saw counts: the simulator puts some objects partly into walls.
double distance_to_rect(const Rect& r, const Point2& p) {
  const double dx = std::max({r.x_min_m - p.x(), 0.0, p.x() - r.x_max_m});
  const double dy = std::max({r.y_min_m - p.y(), 0.0, p.y() - r.y_max_m});
  return std::hypot(dx, dy);
}
constexpr double kOnObjectM = 0.3;

// Frames in which a confident detection of the object's class has a cone over its rectangle.
int frames_detected(const Object& truth, const Observations& obs, int cls) {
  std::set<int> frames;
  const Rect r = truth.rect.normalized();
  const Eigen::Vector2d half(r.width_m() / 2, r.height_m() / 2);
  for (const BearingRay& ray : obs.rays) {
    if (ray.class_index != cls || along_ray_m(ray, r.center()) > 7.5) continue;
    const AngularExtent e = angular_extent(ray, r.center(), half);
    if (!e.empty() && e.hi_rad >= -ray.width_rad / 2 - 0.03 && e.lo_rad <= ray.width_rad / 2 + 0.03)
      frames.insert(ray.frame);
  }
  return static_cast<int>(frames.size());
}

}  // namespace

AuditScenario make_audit_scenario(const ScenarioOptions& options) {
  AuditScenario s;
  s.map = load_semantic_map(source_dir() / "maps/demo-office/demo-office.floorcue.json");
  sim::WorldConfig wc;  // doors, clutter and people as by default
  wc.furniture_shift_sigma_m = 0.7;
  wc.wall_slide_sigma_m = 0.7;
  wc.missing_fraction = 0.1;
  wc.unmapped_fraction = 0.15;
  Rng rng(options.world_seed);
  const sim::World world = sim::make_world(s.map, 0, wc, rng);
  s.truth = s.map;
  std::vector<Object>& objects = s.truth.levels[0].objects;
  objects.clear();
  int next = kFirstAddedId;
  for (const sim::WorldObject& o : world.objects) {
    objects.push_back({o.map_object_id != 0 ? o.map_object_id : next++, o.class_name, o.rect});
  }
  for (int k = 0; k < options.logs; ++k) {
    sim::SimulationConfig sc;
    sc.seed = options.world_seed * 100 + static_cast<uint64_t>(k);
    sc.duration_s = options.duration_s;
    sc.world = sim::WorldConfig::for_true_map();
    sc.random_goals = 14;
    AuditLog log;
    log.file = "sim-" + std::to_string(k) + ".jsonl";
    log.pose_source = "ground_truth";
    std::optional<LogWriter> writer;
    const auto record = [&](const LogRecord& r) {
      if (writer) writer->write(r);
      std::visit(
          Overloaded{[&](const DetectionsRecord& d) {
                       log.detection_count += d.objects.size();
                       log.detections.push_back(d);
                     },
                     [&](const ScanRecord&) { ++log.scans; },
                     [&](const GroundTruthRecord& g) { log.poses.push_back(g); }, [](const OdomRecord&) {},
                     [](const TextRecord&) {}},
          r);
    };
    (void)sim::simulate(
        s.truth, sc,
        [&](const LogHeader& h) {
          log.header = h;
          if (!options.log_dir.empty()) writer.emplace(options.log_dir / log.file, h);
        },
        record);
    if (writer) writer->close();
    s.logs.push_back(std::move(log));
  }
  return s;
}

AuditScores score_audit(const AuditScenario& s, const AuditResult& result, const SemanticMap& audited) {
  AuditScores sc;
  std::vector<double> after;
  std::vector<double> before;
  for (const AuditedObject& o : result.objects) {
    const Object* t = object_with_id(s.truth, o.object_id);
    if (t == nullptr || o.frames < 20) continue;
    const double initial = (o.rect.center() - t->rect.normalized().center()).norm();
    if (initial < 0.5 || initial > 1.25) continue;
    const Object* a = object_with_id(audited, o.object_id);
    after.push_back(a == nullptr ? 10.0
                                 : (a->rect.normalized().center() - t->rect.normalized().center()).norm());
    before.push_back(initial);
  }
  sc.centred_objects = static_cast<int>(after.size());
  sc.median_error_m = scenario_median(after);
  sc.median_error_before_m = scenario_median(before);

  std::set<int> missing_found;
  for (const Finding& f : result.findings) {
    if (f.kind == FindingKind::kMissing) missing_found.insert(f.object_id);
  }
  const AuditConfig config;
  for (const AuditedObject& o : result.objects) {
    if (object_with_id(s.truth, o.object_id) != nullptr || o.expected_frames < config.min_expected_frames)
      continue;
    ++sc.removed_seen;
    if (missing_found.count(o.object_id) > 0) ++sc.removed_found;
  }
  std::vector<AuditedLog> summaries;
  const Observations obs = collect_observations(s.map, s.map.levels[0], s.logs, config, summaries);
  for (const Object& t : s.truth.levels[0].objects) {
    if (t.id < kFirstAddedId) continue;
    if (frames_detected(t, obs, s.map.class_index(t.class_name)) < 20) continue;
    ++sc.added_seen;
    for (const Finding& f : result.findings) {
      if (f.kind == FindingKind::kUnmapped && f.class_name == t.class_name &&
          distance_to_rect(t.rect.normalized(), f.location_m) <= kOnObjectM) {
        ++sc.added_found;
        break;
      }
    }
  }

  for (const Finding& f : result.findings) {
    ++sc.findings;
    bool ok = false;
    if (f.kind == FindingKind::kMoved) {
      const Object* t = object_with_id(s.truth, f.object_id);
      if (t != nullptr) {
        const Point2 c = t->rect.normalized().center();
        ok = (f.location_m - c).norm() < (f.mapped_rect->center() - c).norm();
      }
    } else if (f.kind == FindingKind::kMissing) {
      ok = object_with_id(s.truth, f.object_id) == nullptr;
    } else {
      for (const Object& t : s.truth.levels[0].objects) {
        if (t.class_name != f.class_name || distance_to_rect(t.rect.normalized(), f.location_m) > kOnObjectM)
          continue;
        const Object* mapped = object_with_id(s.map, t.id);
        // A world object the map lacks here: added, or a mapped one farther than any gate.
        if (mapped == nullptr || (mapped->rect.normalized().center() - f.location_m).norm() > 1.6) ok = true;
      }
    }
    if (!ok) {
      ++sc.false_findings;
      char note[160];
      std::snprintf(note, sizeof note, "%s %s #%d at (%.2f, %.2f), %d frames, confidence %.2f",
                    to_string(f.kind), f.class_name.c_str(), f.object_id, f.location_m.x(), f.location_m.y(),
                    f.evidence.frames, f.confidence);
      sc.false_notes.emplace_back(note);
    }
  }
  return sc;
}

}  // namespace floorcue::test
