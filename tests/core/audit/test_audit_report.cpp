#include "core/audit/audit_report.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/audit/audit_apply.hpp"
#include "core/common/schema.hpp"
#include "core/map/native_format.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

SemanticMap demo_office() {
  return load_semantic_map(test::source_dir() / "maps/demo-office/demo-office.floorcue.json");
}

// Three findings on the demo office: plant 13 moved 0.6 m right, drawers 12 missing, a new
// sink; and a moved desk below the confidence asked for.
AuditResult three_findings(const SemanticMap& map) {
  AuditResult r;
  r.level_id = map.levels[0].id;
  r.logs.push_back({"run.jsonl", "ground_truth", 100, 300, 250, 1000});
  const Rect plant = map.levels[0].find_object(13)->rect;
  Finding moved;
  moved.kind = FindingKind::kMoved;
  moved.level_id = r.level_id;
  moved.object_id = 13;
  moved.class_name = "plant";
  moved.mapped_rect = plant;
  moved.proposed_rect = Rect{plant.x_min_m + 0.6, plant.y_min_m, plant.x_max_m + 0.6, plant.y_max_m};
  moved.location_m = moved.proposed_rect->center();
  moved.covariance_m2 = Eigen::Matrix2d::Identity() * 0.01;
  moved.evidence = {40, 9, 55, 1, 0.8, 0};
  moved.confidence = 0.98;
  Finding missing;
  missing.kind = FindingKind::kMissing;
  missing.level_id = r.level_id;
  missing.object_id = 12;
  missing.class_name = "drawers";
  missing.mapped_rect = map.levels[0].find_object(12)->rect;
  missing.location_m = missing.mapped_rect->center();
  missing.evidence.expected_frames = 60;
  missing.confidence = 0.99;
  Finding added;
  added.kind = FindingKind::kUnmapped;
  added.level_id = r.level_id;
  added.class_name = "sink";
  added.proposed_rect = Rect{2.0, 9.0, 2.6, 9.8};
  added.location_m = added.proposed_rect->center();
  added.covariance_m2 = Eigen::Matrix2d::Identity() * 0.02;
  added.evidence = {30, 6, 31, 1, 0.6, 0};
  added.confidence = 0.95;
  Finding unsure = moved;
  unsure.object_id = 9;
  unsure.class_name = "desk";
  unsure.mapped_rect = map.levels[0].find_object(9)->rect;
  unsure.proposed_rect = Rect{0.0, 0.0, 1.0, 1.0};
  unsure.confidence = 0.5;
  r.findings = {moved, missing, added, unsure};
  r.objects.push_back({13, "plant", plant, 40, 50, moved.location_m, 0.1});
  r.objects.push_back({12, "drawers", missing.mapped_rect.value(), 0, 60, std::nullopt, 0.0});
  return r;
}

TEST(AuditReport, JsonMatchesItsSchema) {
  const SemanticMap map = demo_office();
  nlohmann::ordered_json j = audit_report_json(three_findings(map), "demo.floorcue.json", AuditConfig{});
  EXPECT_TRUE(schema_violations(j, "audit-report.schema.json").empty()) << j.dump(2);
  EXPECT_EQ(j["summary"]["moved"], 2);
  EXPECT_EQ(j["findings"][2]["object_id"], nullptr);
  j["findings"][0]["kind"] = "teleported";
  EXPECT_FALSE(schema_violations(j, "audit-report.schema.json").empty());
}

TEST(ApplyFindings, MovesRemovesAndAddsObjectsByIdAboveTheConfidence) {
  const SemanticMap map = demo_office();
  const int next = map.next_object_id();
  const SemanticMap out = apply_findings(map, three_findings(map), 0.9);
  const Level& level = out.levels[0];
  ASSERT_NE(level.find_object(13), nullptr);
  EXPECT_NEAR(level.find_object(13)->rect.center().x(),
              map.levels[0].find_object(13)->rect.center().x() + 0.6, 1e-9);
  EXPECT_EQ(level.find_object(12), nullptr);
  ASSERT_NE(level.find_object(next), nullptr);
  EXPECT_EQ(level.find_object(next)->class_name, "sink");
  EXPECT_EQ(level.find_object(9)->rect, map.levels[0].find_object(9)->rect);  // confidence 0.5 < 0.9
  EXPECT_EQ(level.objects.size(), map.levels[0].objects.size());              // one removed, one added
  EXPECT_TRUE(std::is_sorted(level.objects.begin(), level.objects.end(),
                             [](const Object& a, const Object& b) { return a.id < b.id; }));
}

TEST(ApplyFindings, NeverLintsWorseThanTheInput) {
  const SemanticMap map = demo_office();
  AuditResult r = three_findings(map);
  // A sink proposed off the floor plan would be a lint finding: it is left out, the rest applied.
  r.findings[2].proposed_rect = Rect{-40.0, -40.0, -39.4, -39.2};
  const AppliedFindings applied = apply_findings_lint_safe(map, r, 0.9);
  EXPECT_EQ(applied.skipped, std::vector<size_t>{2});
  EXPECT_EQ(applied.applied, (std::vector<size_t>{0, 1}));
  EXPECT_EQ(applied.map.levels[0].objects.size(), map.levels[0].objects.size() - 1);
}

TEST(AuditPicture, DrawsTheProposedRectangles) {
  const SemanticMap map = demo_office();
  const AuditResult r = three_findings(map);
  const cv::Mat picture = audit_picture(map, r);
  ASSERT_FALSE(picture.empty());
  const std::string md = audit_report_markdown(r, "demo.floorcue.json", "audit.png", 0.9);
  EXPECT_NE(md.find("![The map"), std::string::npos);
  EXPECT_NE(md.find("| F3 | unmapped | new | sink |"), std::string::npos) << md;
}

}  // namespace
}  // namespace floorcue
