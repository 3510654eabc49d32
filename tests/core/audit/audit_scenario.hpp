#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/audit/audit.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue::test {

// A simulated building that differs from maps/demo-office as the "Done when" asks:
// objects shifted and resized (the simulator's world options), some removed, some added. The
// world is drawn once and written as a map (`truth`; added objects get ids from
// kFirstAddedId), and every log drives through that same world with its own route, doors,
// clutter and people.
inline constexpr int kFirstAddedId = 1000;

struct AuditScenario {
  SemanticMap map;    // what is audited: the demo office as mapped
  SemanticMap truth;  // the world's objects; the ids of the map's where they stand for one
  std::vector<AuditLog> logs;
};

struct ScenarioOptions {
  uint64_t world_seed = 1;
  int logs = 4;
  double duration_s = 200.0;
  // Where to write the logs as files too ("" = memory only), e.g. to localize them.
  std::filesystem::path log_dir;
};

[[nodiscard]] AuditScenario make_audit_scenario(const ScenarioOptions& options);

// The figures for one audit of a scenario.
struct AuditScores {
  // Median distance of the audited map's centres to the world's, over the objects with
  // >= 20 frames of detections whose mapped centre was 0.5-1.25 m off; and how many.
  double median_error_m = 0.0;
  double median_error_before_m = 0.0;
  int centred_objects = 0;
  int removed_seen = 0;  // removed from the world, and in view in the logs
  int removed_found = 0;
  int added_seen = 0;  // added to the world, and detected in >= 20 frames
  int added_found = 0;
  int findings = 0;
  int false_findings = 0;
  std::vector<std::string> false_notes;  // what each false finding was
};

[[nodiscard]] AuditScores score_audit(const AuditScenario& s, const AuditResult& result,
                                      const SemanticMap& audited);

}  // namespace floorcue::test
