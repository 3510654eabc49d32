// Linting native files: JSON syntax and schema violations become findings with lines; an
// unreadable floor plan is a finding and the rest is still checked; lint.json parsing.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "core/common/error.hpp"
#include "core/common/json_text.hpp"
#include "core/lint/lint_rule.hpp"
#include "core/map/map_server.hpp"
#include "core/map/native_format.hpp"
#include "tests/core/lint/lint_test_maps.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue::test {
namespace {

// Writes two_rooms() (possibly modified) with its floor plan image into `dir`.
std::filesystem::path write_map(const TempDir& dir, SemanticMap map) {
  save_occupancy_image(map.levels[0].floor_plan.grid, dir / "two_rooms.pgm");
  const auto path = dir / "two_rooms.floorcue.json";
  save_semantic_map(map, path);
  return path;
}

int line_containing(const std::string& text, const std::string& needle) {
  const size_t at = text.find(needle);
  return at == std::string::npos ? 0
                                 : 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

TEST(LintNativeFile, CleanMapOnDiskHasNoFindings) {
  TempDir dir;
  const LintReport report = lint_native_file(write_map(dir, two_rooms()), {});
  EXPECT_TRUE(report.findings.empty()) << report.findings.front().message;
  EXPECT_TRUE(report.complete);
}

TEST(LintNativeFile, FindingsCarryTheLineOfTheirElement) {
  TempDir dir;
  SemanticMap map = two_rooms();
  map.levels[0].find_object(3)->class_name = "plantt";
  const auto path = write_map(dir, map);
  const LintReport report = lint_native_file(path, {});
  ASSERT_EQ(rules_of(report), std::vector<std::string>{"FC102"});
  const std::string text = read_text(path);
  // The object's value starts on the line before its "id": 3.
  EXPECT_EQ(report.findings[0].where.line, line_containing(text, "\"class\": \"plantt\"") - 2);
  EXPECT_EQ(report.findings[0].where.file, path.string());
}

TEST(LintNativeFile, JsonSyntaxErrorIsAFindingWithLineAndColumn) {
  TempDir dir;
  const auto path = dir / "broken.floorcue.json";
  write_text(path, "{\n  \"format\": \"floorcue-semantic-map\",\n  \"version\": 1,\n  \"classes\": [\n");
  const LintReport report = lint_native_file(path, {});
  ASSERT_EQ(rules_of(report), std::vector<std::string>{"FC100"});
  EXPECT_FALSE(report.complete);
  EXPECT_EQ(report.findings[0].severity, Severity::kError);
  EXPECT_GE(report.findings[0].where.line, 4);  // where the text ends
}

TEST(LintNativeFile, ReportsEverySchemaViolationWithItsPointerAndLine) {
  TempDir dir;
  const auto path = write_map(dir, two_rooms());
  // Break two things: the table's rect loses a number, the first class loses its colour.
  auto doc = parse_json(read_text(path), path.string());
  doc["levels"][0]["objects"][1]["rect"] = {1.5, 2.5, 3.5};
  doc["classes"][0].erase("color");
  const std::string text = dump_canonical(doc);
  write_text(path, text);
  const LintReport report = lint_native_file(path, {});
  EXPECT_FALSE(report.complete);
  ASSERT_EQ(report.findings.size(), 2U) << report.findings[0].message;
  std::map<std::string, int> lines;
  for (const Diagnostic& d : report.findings) {
    EXPECT_EQ(d.rule, "FC101");
    lines[d.where.pointer] = d.where.line;
  }
  ASSERT_EQ(lines.count("/levels/0/objects/1/rect"), 1U);
  ASSERT_EQ(lines.count("/classes/0"), 1U);
  EXPECT_EQ(lines["/levels/0/objects/1/rect"], line_containing(text, "[1.5, 2.5, 3.5]"));
  EXPECT_EQ(lines["/classes/0"], line_containing(text, "\"name\": \"sink\"") - 1);
}

TEST(LintNativeFile, NewerFormatVersionIsASchemaFinding) {
  TempDir dir;
  const auto path = write_map(dir, two_rooms());
  std::string text = read_text(path);
  text.replace(text.find("\"version\": 2"), 12, "\"version\": 7");
  write_text(path, text);
  const LintReport report = lint_native_file(path, {});
  ASSERT_EQ(rules_of(report), std::vector<std::string>{"FC101"});
  EXPECT_EQ(report.findings[0].where.pointer, "/version");
}

TEST(LintNativeFile, MissingFloorPlanIsAFindingAndTheRestIsStillChecked) {
  TempDir dir;
  SemanticMap map = two_rooms();
  map.classes.push_back(default_class_for("robot_arm"));
  const auto path = write_map(dir, map);
  std::filesystem::remove(dir / "two_rooms.pgm");
  const LintReport report = lint_native_file(path, {});
  EXPECT_EQ(rules_of(report), (std::vector<std::string>{"FC402", "FC106"}));
  EXPECT_EQ(findings_of(report, rule::kFloorPlanUnreadable)[0].where.pointer, "/levels/0/floor_plan/image");
}

TEST(LintPath, MissingFileIsAnErrorNotAFinding) {
  EXPECT_THROW((void)lint_path("/nonexistent/map.floorcue.json", {}), Error);
}

TEST(LintConfigFile, ReadsRuleLevelsAndParameters) {
  const LintConfig c = parse_lint_config(R"({
    "rules": {"FC601": "error", "room-unnamed": "off"},
    "robot_width_m": 0.7,
    "ambiguity": {"semantic_tolerance_m": 0.5, "allow_mirror": false}
  })",
                                         "lint.json");
  EXPECT_EQ(c.severity_of("FC601"), Severity::kError);
  EXPECT_EQ(c.severity_of("FC302"), std::nullopt);
  EXPECT_EQ(c.severity_of("FC303"), Severity::kWarning);
  EXPECT_DOUBLE_EQ(c.robot_width_m, 0.7);
  EXPECT_DOUBLE_EQ(c.ambiguity.semantic_tolerance_m, 0.5);
  EXPECT_FALSE(c.ambiguity.allow_mirror);
  EXPECT_DOUBLE_EQ(c.ambiguity.geometry_tolerance_m, 0.2);
}

TEST(LintConfigFile, UnknownRuleOrKeyIsAnErrorWithItsLine) {
  try {
    (void)parse_lint_config("{\n  \"rules\": {\n    \"FC999\": \"off\"\n  }\n}\n", "lint.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_EQ(e.where().pointer, "/rules/FC999");
  }
  EXPECT_THROW((void)parse_lint_config(R"({"robot_width": 0.7})", "lint.json"), Error);
  EXPECT_THROW((void)parse_lint_config(R"({"rules": {"FC601": "loud"}})", "lint.json"), Error);
}

TEST(LintConfigFile, RuleAssignmentsAreChecked) {
  LintConfig c;
  set_rule_level(c, "ambiguous-rooms=error");
  EXPECT_EQ(c.severity_of("FC601"), Severity::kError);
  EXPECT_THROW(set_rule_level(c, "FC601"), Error);
  EXPECT_THROW(set_rule_level(c, "FC601=loud"), Error);
  EXPECT_THROW(set_rule_level(c, "FC999=off"), Error);
}

}  // namespace
}  // namespace floorcue::test
