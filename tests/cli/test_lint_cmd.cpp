// `floorcue lint` end to end: exit codes, formats, --rule, --config, --explain.
#include <gtest/gtest.h>

#include "core/map/map_server.hpp"
#include "core/map/native_format.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue::test {
namespace {

// A one-room map: a 4 m x 3 m room with a table; `class_name` lets a test break it.
std::filesystem::path write_room(const TempDir& dir, const std::string& class_name = "table") {
  OccupancyGrid grid(80, 60, 0.05, Point2::Zero(), 0);
  for (int c = 0; c < 80; ++c) {
    grid.set_value(c, 0, 100);
    grid.set_value(c, 59, 100);
  }
  for (int r = 0; r < 60; ++r) {
    grid.set_value(0, r, 100);
    grid.set_value(79, r, 100);
  }
  save_occupancy_image(grid, dir / "room.pgm");
  SemanticMap map;
  map.classes = default_classes();
  map.categories = default_categories();
  Level level;
  level.id = "0";
  level.floor_plan.image = "room.pgm";
  level.rooms.push_back({1, "lab", "office", {{0.05, 0.05}, {3.95, 0.05}, {3.95, 2.95}, {0.05, 2.95}}});
  level.objects.push_back({1, class_name, {1, 1, 2, 1.5}});
  map.levels.push_back(level);
  const auto path = dir / "room.floorcue.json";
  save_semantic_map(map, path);
  return path;
}

using test::shell_quote;

TEST(LintCommand, CleanMapExitsZero) {
  TempDir dir;
  const CommandResult r = run_floorcue("lint " + shell_quote(write_room(dir)));
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("0 errors, 0 warnings, 0 info in 0 of 1 file"), std::string::npos) << r.out;
}

TEST(LintCommand, ErrorFindingExitsOneAndIsGroupedUnderTheFile) {
  TempDir dir;
  const auto path = write_room(dir, "sofaa");
  const CommandResult r = run_floorcue("lint " + shell_quote(path));
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_EQ(r.out.rfind(path.string() + "\n", 0), 0U) << r.out;
  EXPECT_NE(r.out.find("error   FC102 unknown-class"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find('\033'), std::string::npos);  // not a TTY: no colour
}

TEST(LintCommand, FailOnWarningAndRuleOverrides) {
  TempDir dir;
  const auto path = write_room(dir, "chair");  // FC401 dynamic-class-object: a warning
  EXPECT_EQ(run_floorcue("lint " + shell_quote(path)).exit_code, 0);
  EXPECT_EQ(run_floorcue("lint --fail-on warning " + shell_quote(path)).exit_code, 1);
  EXPECT_EQ(run_floorcue("lint --rule FC401=error " + shell_quote(path)).exit_code, 1);
  EXPECT_EQ(
      run_floorcue("lint --fail-on warning --rule dynamic-class-object=off " + shell_quote(path)).exit_code,
      0);
}

TEST(LintCommand, ConfigFileSetsRulesAndCommandLineWins) {
  TempDir dir;
  const auto path = write_room(dir, "chair");
  write_text(dir / "lint.json", R"({"rules": {"FC401": "error"}})");
  EXPECT_EQ(
      run_floorcue("lint --config " + shell_quote(dir / "lint.json") + " " + shell_quote(path)).exit_code, 1);
  EXPECT_EQ(run_floorcue("lint --config " + shell_quote(dir / "lint.json") + " --rule FC401=warning " +
                         shell_quote(path))
                .exit_code,
            0);
  write_text(dir / "bad.json", R"({"rules": {"FC401": "loud"}})");
  const CommandResult bad =
      run_floorcue("lint --config " + shell_quote(dir / "bad.json") + " " + shell_quote(path));
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("bad.json"), std::string::npos) << bad.err;
}

TEST(LintCommand, UsageAndIoErrorsExitTwo) {
  TempDir dir;
  EXPECT_EQ(run_floorcue("lint").exit_code, 2);
  EXPECT_EQ(run_floorcue("lint --rule FC999=off " + shell_quote(write_room(dir))).exit_code, 2);
  EXPECT_EQ(run_floorcue("lint --format xml " + shell_quote(write_room(dir))).exit_code, 2);
  const CommandResult missing =
      run_floorcue("lint " + shell_quote(dir / "nope.floorcue.json") + " " + shell_quote(write_room(dir)));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("nope.floorcue.json"), std::string::npos) << missing.err;
  EXPECT_NE(missing.out.find("in 0 of 1 file"), std::string::npos)
      << missing.out;  // the other file was linted
}

TEST(LintCommand, SchemaViolationIsAFindingNotACrash) {
  TempDir dir;
  write_text(dir / "bad.floorcue.json", "{\"format\": \"floorcue-semantic-map\", \"version\": 1}\n");
  const CommandResult r = run_floorcue("lint --format github " + shell_quote(dir / "bad.floorcue.json"));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("::error file=" + (dir / "bad.floorcue.json").string() +
                       ",line=1,title=FC101 schema-violation::"),
            std::string::npos)
      << r.out;
}

TEST(LintCommand, JsonAndJunitFormats) {
  TempDir dir;
  const auto path = write_room(dir, "sofaa");
  const CommandResult json = run_floorcue("lint --format json " + shell_quote(path));
  EXPECT_EQ(json.exit_code, 1);
  const auto doc = nlohmann::json::parse(json.out);
  EXPECT_EQ(doc["files"][0]["findings"][0]["rule"], "FC102");
  const CommandResult junit = run_floorcue("lint --format junit " + shell_quote(path));
  EXPECT_NE(junit.out.find("<failure type=\"error\""), std::string::npos) << junit.out;
}

TEST(LintCommand, ExplainAndListRules) {
  const CommandResult e = run_floorcue("lint --explain FC601");
  EXPECT_EQ(e.exit_code, 0);
  EXPECT_EQ(e.out.rfind("FC601 ambiguous-rooms (default: warning)", 0), 0U) << e.out;
  EXPECT_NE(e.out.find("1.25 m"), std::string::npos);
  EXPECT_EQ(run_floorcue("lint --explain FC999").exit_code, 2);
  const CommandResult l = run_floorcue("lint --list-rules");
  EXPECT_NE(l.out.find("| FC102 | `unknown-class` | error |"), std::string::npos) << l.out;
}

}  // namespace
}  // namespace floorcue::test
