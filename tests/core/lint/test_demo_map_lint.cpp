// The project's example map (maps/demo-office): a floor of congruent rooms where only the
// objects tell the rooms apart.
#include <gtest/gtest.h>

#include <map>

#include "core/lint/lint.hpp"
#include "core/lint/lint_rule.hpp"
#include "core/map/native_format.hpp"
#include "tests/core/lint/lint_test_maps.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue::test {
namespace {

std::filesystem::path demo() { return source_dir() / "maps" / "demo-office" / "demo-office.floorcue.json"; }

TEST(LintDemoOffice, IsLintClean) {
  // The quick start and CI lint this map; any finding is a defect of the example.
  const LintReport report = lint_native_file(demo(), {});
  for (const Diagnostic& d : report.findings) ADD_FAILURE() << d.rule << ": " << d.message;
}

TEST(LintDemoOffice, WithoutItsFurnitureAndSignsAllEightRoomsAreOneAmbiguousGroup) {
  // The floor plan is point-symmetric and the eight rooms are congruent (the south row is
  // the north row turned by 180 degrees): with only the doors left, nothing tells them apart.
  SemanticMap map = load_semantic_map(demo());
  std::vector<Object>& objects = map.levels[0].objects;
  std::erase_if(objects, [](const Object& o) { return o.class_name != "door"; });
  map.levels[0].signs.clear();
  const LintReport report = lint_map(map, {});
  const auto found = findings_of(report, rule::kAmbiguousRooms);
  ASSERT_EQ(found.size(), 1U);
  int named = 0;
  for (const Room& r : map.levels[0].rooms) {
    if (found[0].message.find("room " + std::to_string(r.id) + " (") != std::string::npos) ++named;
  }
  EXPECT_EQ(named, 8) << found[0].message;  // every room but the corridor
  EXPECT_EQ(found[0].message.find("(Corridor)"), std::string::npos);
}

TEST(LintDemoOffice, ItsDoorSignsAloneTellTheRoomsApart) {
  SemanticMap map = load_semantic_map(demo());
  ASSERT_EQ(map.levels[0].signs.size(), 8U);
  std::erase_if(map.levels[0].objects, [](const Object& o) { return o.class_name != "door"; });
  EXPECT_TRUE(findings_of(lint_map(map, {}), rule::kAmbiguousRooms).empty());
}

TEST(LintDemoOffice, TwoRoomsOfOneNameAreAnAmbiguityThatNamesTheirSigns) {
  // Office 102 and Office 105 are twins (turned by 180 degrees); with the furniture gone and
  // the same name, their signs read alike: FC701 for the signs, FC601 for the rooms.
  SemanticMap map = load_semantic_map(demo());
  Level& level = map.levels[0];
  std::erase_if(level.objects, [](const Object& o) { return o.class_name != "door"; });
  for (Room& r : level.rooms) {
    if (r.name == "Office 105") r.name = "Office 102";
  }
  const LintReport report = lint_map(map, {});
  const auto same = findings_of(report, rule::kSignSameText);
  ASSERT_EQ(same.size(), 1U);
  EXPECT_NE(same[0].message.find("sign 2 (\"Office 102\") and sign 7 (\"Office 102\") read the same"),
            std::string::npos)
      << same[0].message;
  const auto ambiguous = findings_of(report, rule::kAmbiguousRooms);
  ASSERT_EQ(ambiguous.size(), 1U);
  const std::string& m = ambiguous[0].message;
  EXPECT_NE(m.find("room 3 (Office 102) and room 8 (Office 102)"), std::string::npos) << m;
  EXPECT_NE(m.find("their signs 2 (\"Office 102\"), 7 (\"Office 102\")"), std::string::npos) << m;
}

}  // namespace
}  // namespace floorcue::test
