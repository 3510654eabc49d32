// Output formats on a fixed fixture: JSON against its schema, GitHub annotations and JUnit
// XML byte for byte, text grouping and colour.
#include <gtest/gtest.h>

#include "core/common/schema.hpp"
#include "core/lint/report_format.hpp"
#include "tests/core/lint/lint_test_maps.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue::test {
namespace {

std::vector<LintReport> fixture() {
  Diagnostic unknown;
  unknown.rule = "FC102";
  unknown.severity = Severity::kError;
  unknown.message = "object 7 has class \"sofaa\", which the class list does not define";
  unknown.where = {"maps/a.floorcue.json", 42, 0, "/levels/0/objects/3"};
  unknown.level = 0;
  unknown.object_id = 7;
  unknown.x_m = 1.5;
  unknown.y_m = -2.25;
  Diagnostic unnamed;
  unnamed.rule = "FC302";
  unnamed.severity = Severity::kWarning;
  unnamed.message = "room 3 has no name, 100% sure: really";
  unnamed.where = {"maps/a.floorcue.json", 0, 0, ""};
  unnamed.level = 0;
  unnamed.room_id = 3;
  return {LintReport{"maps/a.floorcue.json", {unknown, unnamed}, true},
          LintReport{"maps/b.floorcue.json", {}, true}};
}

TEST(LintReportJson, ValidatesAgainstItsSchema) {
  const auto doc = report_json(fixture(), {});
  const auto violations = schema_violations(doc, "lint-report.schema.json");
  EXPECT_TRUE(violations.empty()) << violations.front().pointer << ": " << violations.front().message;
  EXPECT_EQ(doc["counts"]["error"], 1);
  EXPECT_EQ(doc["files"][0]["findings"][0]["name"], "unknown-class");
  EXPECT_EQ(doc["files"][0]["findings"][0]["line"], 42);
  EXPECT_FALSE(doc["files"][0]["findings"][1].contains("line"));
  EXPECT_FALSE(doc["passed"].get<bool>());
}

TEST(LintReportJson, SchemaRejectsAFindingWithoutRule) {
  auto doc = report_json(fixture(), {});
  doc["files"][0]["findings"][0].erase("rule");
  EXPECT_FALSE(schema_violations(doc, "lint-report.schema.json").empty());
}

TEST(LintReportJson, RealLintOutputValidates) {
  SemanticMap map = two_rooms();
  map.levels[0].objects[0].class_name = "chair";
  map.levels[0].rooms[0].name.clear();
  map.levels[0].objects[1].rect = {5, 5, 1, 1};
  const auto doc = report_json({lint(map)}, {.fail_on = Severity::kWarning});
  EXPECT_GE(doc["files"][0]["findings"].size(), 3U);
  const auto violations = schema_violations(doc, "lint-report.schema.json");
  EXPECT_TRUE(violations.empty()) << violations.front().pointer << ": " << violations.front().message;
}

TEST(LintReportGithub, WritesOneEscapedAnnotationPerFinding) {
  EXPECT_EQ(
      format_github(fixture()),
      "::error file=maps/a.floorcue.json,line=42,title=FC102 unknown-class::object 7 has class \"sofaa\", "
      "which the class list does not define [level 0, object 7, at (1.50, -2.25), /levels/0/objects/3]\n"
      "::warning file=maps/a.floorcue.json,title=FC302 room-unnamed::room 3 has no name, 100%25 sure: really "
      "[level 0, room 3]\n");
}

TEST(LintReportJunit, FailsFindingsAtFailOnAndPassesCleanFiles) {
  EXPECT_EQ(
      format_junit(fixture(), {}),
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<testsuites name=\"floorcue lint\" tests=\"3\" failures=\"1\">\n"
      "  <testsuite name=\"maps/a.floorcue.json\" tests=\"2\" failures=\"1\" errors=\"0\" skipped=\"0\">\n"
      "    <testcase classname=\"maps/a.floorcue.json\" name=\"FC102 unknown-class (line 42)\">\n"
      "      <failure type=\"error\" message=\"object 7 has class &quot;sofaa&quot;, which the class list "
      "does not define\">object 7 has class &quot;sofaa&quot;, which the class list does not define [level "
      "0, "
      "object 7, at (1.50, -2.25), /levels/0/objects/3]</failure>\n"
      "    </testcase>\n"
      "    <testcase classname=\"maps/a.floorcue.json\" name=\"FC302 room-unnamed\">\n"
      "      <system-out>warning: room 3 has no name, 100% sure: really [level 0, room 3]</system-out>\n"
      "    </testcase>\n"
      "  </testsuite>\n"
      "  <testsuite name=\"maps/b.floorcue.json\" tests=\"1\" failures=\"0\" errors=\"0\" skipped=\"0\">\n"
      "    <testcase classname=\"maps/b.floorcue.json\" name=\"lint\"/>\n"
      "  </testsuite>\n"
      "</testsuites>\n");
  EXPECT_NE(format_junit(fixture(), {.fail_on = Severity::kWarning}).find("failures=\"2\""),
            std::string::npos);
}

TEST(LintReportText, GroupsByFileAndColoursOnlyWhenAsked) {
  const std::string plain = format_text(fixture(), {});
  EXPECT_EQ(
      plain,
      "maps/a.floorcue.json\n"
      "  42: error   FC102 unknown-class: object 7 has class \"sofaa\", which the class list does not define "
      "[level 0, object 7, at (1.50, -2.25), /levels/0/objects/3]\n"
      "  warning FC302 room-unnamed: room 3 has no name, 100% sure: really [level 0, room 3]\n"
      "\n"
      "1 error, 1 warning, 0 info in 1 of 2 files\n");
  EXPECT_EQ(plain.find('\033'), std::string::npos);
  EXPECT_NE(format_text(fixture(), {.color = true}).find("\033[1;31merror"), std::string::npos);
}

TEST(LintRuleTable, ListsEveryRule) {
  // docs/lint-rules.md promises that `floorcue lint --list-rules` prints its table: the page must
  // hold the generated table verbatim, under "## Rules", so that a rule missing from either (or
  // a summary, name or default changed in one only) fails here.
  const std::string docs = read_text(source_dir() / "docs" / "lint-rules.md");
  const std::string table = rules_markdown_table();
  const size_t at = docs.find("\n" + table + "\n");
  EXPECT_NE(at, std::string::npos)
      << "docs/lint-rules.md does not hold the table `floorcue lint --list-rules` "
         "prints; paste it under \"## Rules\":\n"
      << table;
  EXPECT_GT(at, docs.find("\n## Rules\n"));
  // Each rule on a row of its own, once (ids are never reused).
  for (const LintRule& r : lint_rules()) {
    const std::string row = "\n| " + std::string(r.id) + " | `" + std::string(r.name) + "` |";
    EXPECT_NE(docs.find(row), std::string::npos) << r.id;
    EXPECT_EQ(docs.find(row), docs.rfind(row)) << r.id << " is listed twice";
  }
}

}  // namespace
}  // namespace floorcue::test
