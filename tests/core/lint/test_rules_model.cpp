// Golden tests for the model rules: each builds the clean two-room map, breaks one thing,
// and checks that exactly the expected rule fires at the expected place, while the
// unbroken map (the near-identical "good" case) does not fire it.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "core/lint/lint_rule.hpp"
#include "tests/core/lint/lint_test_maps.hpp"

namespace floorcue::test {
namespace {

TEST(LintTwoRooms, IsCleanWithTheDefaults) {
  const LintReport report = lint(two_rooms());
  EXPECT_TRUE(report.findings.empty())
      << report.findings.front().rule << ": " << report.findings.front().message;
  EXPECT_TRUE(report.complete);
}

TEST(LintRuleFC102, FlagsAnObjectWhoseClassIsNotDefined) {
  SemanticMap map = two_rooms();
  map.levels[0].objects[2].class_name = "plantt";
  const LintReport report = lint(map);
  ASSERT_EQ(rules_of(report), std::vector<std::string>{"FC102"});
  const Diagnostic& d = report.findings[0];
  EXPECT_EQ(d.severity, Severity::kError);
  EXPECT_EQ(d.object_id, 3);
  EXPECT_EQ(d.level, 0);
  EXPECT_EQ(d.where.pointer, "/levels/0/objects/2");
  EXPECT_NE(d.message.find("\"plantt\""), std::string::npos);
}

TEST(LintRuleFC103, FlagsARoomWhoseCategoryIsNotDefined) {
  SemanticMap map = two_rooms();
  map.levels[0].rooms[1].category = "ofice";
  const LintReport report = lint(map);
  ASSERT_EQ(rules_of(report), std::vector<std::string>{"FC103"});
  EXPECT_EQ(report.findings[0].room_id, 2);
  EXPECT_EQ(report.findings[0].where.pointer, "/levels/0/rooms/1");
}

TEST(LintRuleFC104, FlagsTheSecondUseOfARoomIdAndOfAnObjectId) {
  SemanticMap map = two_rooms();
  map.levels[0].rooms[1].id = 1;
  map.levels[0].objects[2].id = 2;
  std::map<std::string, std::string> by_pointer;
  for (const Diagnostic& d : findings_of(lint(map), rule::kDuplicateId))
    by_pointer[d.where.pointer] = d.message;
  ASSERT_EQ(by_pointer.size(), 2U);
  ASSERT_EQ(by_pointer.count("/levels/0/rooms/1"), 1U);  // the second use is flagged, not the first
  ASSERT_EQ(by_pointer.count("/levels/0/objects/2"), 1U);
  EXPECT_NE(by_pointer["/levels/0/objects/2"].find("a table"), std::string::npos);
}

TEST(LintRuleFC104, AcceptsIdsThatOnlyLookAlikeAcrossRoomsAndObjects) {
  SemanticMap map = two_rooms();  // room 1 and object 1 coexist: different id spaces
  EXPECT_TRUE(findings_of(lint(map), rule::kDuplicateId).empty());
}

TEST(LintRuleFC105, FlagsADuplicateClassCategoryAndLevelId) {
  SemanticMap map = two_rooms();
  map.classes.push_back(default_class_for("door"));
  map.categories.push_back("office");
  Level second = map.levels[0];
  for (Object& o : second.objects) o.id += 100;
  for (Room& r : second.rooms) r.id += 100;
  map.levels.push_back(second);
  std::set<std::string> pointers;
  for (const Diagnostic& d : findings_of(lint(map), rule::kDuplicateName)) pointers.insert(d.where.pointer);
  EXPECT_EQ(pointers, (std::set<std::string>{"/classes/14", "/categories/4", "/levels/1/id"}));
}

TEST(LintRuleFC401, FlagsAChairAndAClassMarkedDynamic) {
  SemanticMap map = two_rooms();
  map.levels[0].objects.push_back({4, "chair", map.levels[0].objects[1].rect});
  map.find_class("plant")->dynamic = true;
  const auto found = findings_of(lint(map), rule::kDynamicClassObject);
  ASSERT_EQ(found.size(), 2U);
  EXPECT_EQ(found[0].object_id, 3);  // the plant, dynamic by the map's own flag
  EXPECT_EQ(found[1].object_id, 4);  // the chair, dynamic by class (paper Table I)
}

TEST(LintRuleFC401, ConfigListDecidesForClassesTheMapDoesNotMarkDynamic) {
  SemanticMap map = two_rooms();
  map.find_class("chair")->dynamic = false;
  map.levels[0].objects.push_back({4, "chair", map.levels[0].objects[1].rect});
  EXPECT_EQ(findings_of(lint(map), rule::kDynamicClassObject).size(), 1U);
  LintConfig config;
  config.dynamic_classes.clear();
  EXPECT_TRUE(findings_of(lint(map, config), rule::kDynamicClassObject).empty());
}

TEST(LintRuleFC402, FlagsAClassWithoutConfidenceThreshold) {
  SemanticMap map = two_rooms();
  map.classes.push_back(default_class_for("robot_arm"));  // unknown to the paper: no threshold
  const LintReport report = lint(map);
  ASSERT_EQ(rules_of(report), std::vector<std::string>{"FC402"});
  EXPECT_EQ(report.findings[0].where.pointer, "/classes/14");
}

TEST(LintRuleLevels, OffDropsARuleAndErrorRaisesIt) {
  SemanticMap map = two_rooms();
  map.classes.push_back(default_class_for("robot_arm"));
  LintConfig config;
  set_rule_level(config, "class-without-threshold=error");
  ASSERT_EQ(lint(map, config).findings.size(), 1U);
  EXPECT_EQ(lint(map, config).findings[0].severity, Severity::kError);
  set_rule_level(config, "FC402=off");
  EXPECT_TRUE(lint(map, config).findings.empty());
}

TEST(LintRuleCatalog, IdsAreUniqueSortedAndExplained) {
  std::string previous;
  for (const LintRule& r : lint_rules()) {
    EXPECT_GT(std::string(r.id), previous);
    previous = std::string(r.id);
    EXPECT_FALSE(r.name.empty());
    EXPECT_FALSE(r.summary.empty());
    EXPECT_GT(r.explanation.size(), r.summary.size()) << r.id;
    EXPECT_EQ(find_lint_rule(r.name), &r);
    EXPECT_EQ(find_lint_rule(r.id), &r);
  }
  EXPECT_EQ(find_lint_rule("fc601"), find_lint_rule("FC601"));
  EXPECT_EQ(find_lint_rule("FC999"), nullptr);
}

}  // namespace
}  // namespace floorcue::test
