// The issue's "Done when" on simulated worlds (issue 22): fixed seeds, the world's true objects
// known, the audit scored against them.

#include <gtest/gtest.h>

#include <iostream>

#include "core/audit/audit.hpp"
#include "tests/core/audit/audit_scenario.hpp"

namespace floorcue::test {
namespace {

void print_scores(const char* what, const AuditScores& s) {
  std::cout << what << ": centres " << s.median_error_before_m << " m -> " << s.median_error_m << " m (median of "
            << s.centred_objects << "), removed found " << s.removed_found << "/" << s.removed_seen
            << ", added found " << s.added_found << "/" << s.added_seen << ", false findings " << s.false_findings
            << "/" << s.findings << "\n";
  for (const std::string& n : s.false_notes) std::cout << "  false: " << n << "\n";
}

TEST(AuditSimulated, GroundTruthPosesMeetTheIssuesTargets) {
  int removed_seen = 0, removed_found = 0, added_seen = 0, added_found = 0, findings = 0, false_findings = 0;
  for (const uint64_t world : {1, 2}) {
    ScenarioOptions o;
    o.world_seed = world;
    const AuditScenario s = make_audit_scenario(o);
    const AuditResult r = audit_map(s.map, 0, s.logs);
    const SemanticMap audited = apply_findings(s.map, r, AuditConfig{}.apply_confidence);
    const AuditScores sc = score_audit(s, r, audited);
    print_scores(("world " + std::to_string(world)).c_str(), sc);
    EXPECT_GE(sc.centred_objects, 5) << "too few shifted objects to judge";
    EXPECT_LE(sc.median_error_m, 0.3) << "world " << world;
    removed_seen += sc.removed_seen;
    removed_found += sc.removed_found;
    added_seen += sc.added_seen;
    added_found += sc.added_found;
    findings += sc.findings;
    false_findings += sc.false_findings;
  }
  ASSERT_GT(removed_seen, 0);
  ASSERT_GT(added_seen, 0);
  EXPECT_GE(removed_found, 0.9 * removed_seen);
  EXPECT_GE(added_found, 0.9 * added_seen);
  EXPECT_LE(false_findings, 0.1 * findings);
}

TEST(AuditSimulated, DISABLED_Dump) {
  ScenarioOptions o;
  o.world_seed = 2;
  const AuditScenario s = make_audit_scenario(o);
  const AuditResult r = audit_map(s.map, 0, s.logs);
  for (const Object& t : s.truth.levels[0].objects) {
    const Object* m = s.map.levels[0].find_object(t.id);
    std::cout << "truth " << t.id << " " << t.class_name << " " << t.rect.center().transpose() << " size "
              << t.rect.width_m() << "x" << t.rect.height_m();
    if (m) std::cout << "  mapped " << m->rect.center().transpose();
    for (const AuditedObject& a : r.objects) {
      if (a.object_id != t.id) continue;
      std::cout << " frames " << a.frames << " exp " << a.expected_frames;
      if (a.estimate_m) std::cout << " est " << a.estimate_m->transpose() << " err " << (*a.estimate_m - t.rect.center()).norm();
    }
    std::cout << "\n";
  }
}

}  // namespace
}  // namespace floorcue::test
