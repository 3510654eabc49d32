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

TEST(LintDemoOffice, HasNoErrorsAndNoAmbiguousRooms) {
  if (!std::filesystem::exists(demo())) GTEST_SKIP() << "maps/demo-office not present";
  const LintReport report = lint_native_file(demo(), {});
  EXPECT_FALSE(report.fails(Severity::kError));
  EXPECT_TRUE(findings_of(report, rule::kAmbiguousRooms).empty());
  // FC401 warnings are allowed here: the example holds 17 chairs and a cardboard box,
  // dynamic classes (the lead has been told). Any other finding is a defect of the example.
  for (const Diagnostic& d : report.findings) EXPECT_EQ(d.rule, "FC401") << d.message;
}

TEST(LintDemoOffice, WithoutItsFurnitureAllEightRoomsAreOneAmbiguousGroup) {
  if (!std::filesystem::exists(demo())) GTEST_SKIP() << "maps/demo-office not present";
  // The floor plan is point-symmetric and the eight rooms are congruent (the south row is
  // the north row turned by 180 degrees): with only the doors left, nothing tells them apart.
  SemanticMap map = load_semantic_map(demo());
  std::vector<Object>& objects = map.levels[0].objects;
  std::erase_if(objects, [](const Object& o) { return o.class_name != "door"; });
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

}  // namespace
}  // namespace floorcue::test
