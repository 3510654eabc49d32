#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/audit/audit_config.hpp"
#include "core/audit/audit_log.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue {

// `floorcue audit` (issue 22): the map checked against what the robot saw (docs/audit.md).
enum class FindingKind {
  kMoved,     // a mapped object is elsewhere: the detections triangulate away from its rectangle
  kMissing,   // a mapped object was in view in many frames and never detected
  kUnmapped,  // detections of one class agree on a place where no object of the class is mapped
};
[[nodiscard]] const char* to_string(FindingKind kind);

// What a finding rests on. Frames are camera images at distinct times (all cameras of one
// instant are one frame); views are the 0.5 m cells the cameras saw it from.
struct Evidence {
  int frames = 0;
  int views = 0;
  int rays = 0;  // detections
  int logs = 0;
  double bearing_spread_rad = 0.0;  // widest angle between two of the detections' bearings
  int expected_frames = 0;          // frames in which the mapped object was in view (missing)
};

struct Finding {
  FindingKind kind = FindingKind::kMoved;
  std::string level_id;
  int object_id = 0;  // the mapped object (moved, missing); 0 for unmapped
  std::string class_name;
  Point2 location_m = Point2::Zero();            // proposed centre (moved, unmapped), mapped centre (missing)
  std::optional<Rect> mapped_rect;               // moved, missing
  std::optional<Rect> proposed_rect;             // moved, unmapped
  std::optional<Eigen::Matrix2d> covariance_m2;  // of the proposed centre
  Evidence evidence;
  double confidence = 0.0;  // in [0, 1]; docs/audit.md says how each kind's is computed
};

// Every mapped object of a static class, audited or not.
struct AuditedObject {
  int object_id = 0;
  std::string class_name;
  Rect rect;
  int frames = 0;                    // frames with a detection associated with it
  int expected_frames = 0;           // frames in which its rectangle was in view
  std::optional<Point2> estimate_m;  // when the detections pin its place down
  double sd_m = 0.0;                 // the estimate's largest standard deviation
};

struct AuditedLog {
  std::string file;
  std::string pose_source;
  int frames = 0;
  size_t detections = 0;
  int rays = 0;  // confident detections of static classes with a pose
  size_t scans = 0;
};

struct AuditResult {
  std::string level_id;
  size_t level = 0;
  std::vector<AuditedLog> logs;
  std::vector<Finding> findings;  // moved, missing, unmapped; each by object id / position
  std::vector<AuditedObject> objects;
};

// Audits level `level` of `map` against `logs`. floorcue::Error naming the log when its poses
// lie off the level's free space (more than config.max_off_map_fraction of those at its
// detections), or none of its detections has a pose. Deterministic for a config.seed.
[[nodiscard]] AuditResult audit_map(const SemanticMap& map, size_t level, const std::vector<AuditLog>& logs,
                                    const AuditConfig& config = {});

// The map with the findings of at least `min_confidence` applied to level result.level:
// moved objects get the proposed rectangle and keep their ids, missing objects are removed,
// unmapped ones are added with new ids (SemanticMap::next_object_id). Elements sorted by id.
[[nodiscard]] SemanticMap apply_findings(const SemanticMap& map, const AuditResult& result,
                                         double min_confidence);

}  // namespace floorcue
