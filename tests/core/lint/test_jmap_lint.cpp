// The real JMap (../shared/data/hsmcl-jmap, hand-made by the paper's authors, not free of
// defects): every finding was checked by hand against floor.config and the rendered map
// (`floorcue render ../shared/data/hsmcl-jmap`); each expectation says why it is right.
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "core/lint/lint.hpp"
#include "core/lint/lint_rule.hpp"
#include "core/map/maphisto.hpp"
#include "tests/core/lint/lint_test_maps.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue::test {
namespace {

LintReport lint_jmap(const LintConfig& config = {}) {
  return lint_path(shared_data_dir() / "hsmcl-jmap", config);
}

TEST(LintJMap, FindsExactlyTheDefectsCheckedByHand) {
  FLOORCUE_REQUIRE_SHARED_DATA("hsmcl-jmap");
  const LintReport report = lint_jmap();
  ASSERT_TRUE(report.complete);
  std::map<std::string, int> by_rule;
  for (const Diagnostic& d : report.findings) ++by_rule[d.rule];
  // FC302 x 9: rooms[0..6], [12] and [13] are named "NotValid" in floor.config, MAPhisto's
  //   word for "no name" (the two corridors 4 and 13, room 12, and the unlabelled offices of
  //   the lower floor).
  // FC503 x 21: the importer's own warnings. 20 doors are listed in both rooms they join
  //   (floor.config repeats the same door rectangle in two rooms' object lists: counted by
  //   hand, 20 repeated rectangles, all of class door), and object id 4085 is used twice (the
  //   sofa in rooms[10] and the extinguisher in rooms[13]).
  // Nothing else. In particular no FC601: the look-alike offices differ by more than
  //   0.2 m in their walls or door gaps, no FC201 (no rectangle in floor.config is
  //   inverted), no FC401 (no cardboard, chair or people object), no FC306 (roomseg.png
  //   covers the free space), no FC307 (a 0.5 m robot passes every door gap; the two floors
  //   are two separate groups of rooms, which FC307 does not flag).
  EXPECT_EQ(by_rule, (std::map<std::string, int>{{"FC302", 9}, {"FC503", 21}}));
  std::set<int> unnamed;
  for (const Diagnostic& d : findings_of(report, rule::kRoomUnnamed)) {
    unnamed.insert(*d.room_id);
    EXPECT_GT(d.where.line, 0) << "points into floor.config";
    EXPECT_EQ(d.where.pointer, "/rooms/" + std::to_string(*d.room_id));  // ids equal indices in JMap
  }
  EXPECT_EQ(unnamed, (std::set<int>{0, 1, 2, 3, 4, 5, 6, 12, 13}));
  int merged_doors = 0;
  for (const Diagnostic& d : findings_of(report, rule::kImportWarning)) {
    EXPECT_GT(d.where.line, 0);
    EXPECT_EQ(std::filesystem::path(d.where.file).filename().string(), "floor.config");
    if (d.message.find("the same door") != std::string::npos) ++merged_doors;
  }
  EXPECT_EQ(merged_doors, 20);
}

TEST(LintJMap, RoomsOneAndTwoAreGeometricTwinsThatOnlyTheirObjectsTellApart) {
  FLOORCUE_REQUIRE_SHARED_DATA("hsmcl-jmap");
  // Checked by hand on JMap.png and roomseg.png: the free space of "Room 1" (rooms[14]) spans
  // columns 368..443 and rows 9..104, that of "Room 2" (rooms[15]) columns 297..364 and rows
  // 9..105, both with the door in the south wall. Centred on each other, every wall lies
  // within 4 px = 0.2 m of the other room's (Room 1 is 0.4 m wider, 0.2 m on each side):
  // congruent at the default tolerance. Both hold the same classes (sink, door, two
  // whiteboards, table, storage), placed differently by more than 1.25 m, so the full map
  // has no FC601 (first test) while the map without objects has exactly this pair.
  MaphistoImport imported = import_maphisto(shared_data_dir() / "hsmcl-jmap");
  imported.map.levels[0].objects.clear();
  const auto found = findings_of(lint_map(imported.map, {}), rule::kAmbiguousRooms);
  ASSERT_EQ(found.size(), 1U);
  EXPECT_EQ(found[0].room_id, 14);
  EXPECT_NE(found[0].message.find("room 14 (Room 1) and room 15 (Room 2) look the same"), std::string::npos)
      << found[0].message;
}

}  // namespace
}  // namespace floorcue::test
