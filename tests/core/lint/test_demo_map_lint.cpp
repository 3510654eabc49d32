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

TEST(LintDemoOffice, WithoutItsFurnitureAllEightRoomsAreOneAmbiguousGroup) {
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
