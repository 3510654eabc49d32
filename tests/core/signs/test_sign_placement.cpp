#include "core/signs/sign_placement.hpp"

#include <gtest/gtest.h>

#include "core/map/native_format.hpp"
#include "core/signs/sign_reading.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

SemanticMap demo_map() { return load_semantic_map(test::source_dir() / "maps/demo-office/demo-office.floorcue.json"); }

TEST(SignPlacement, DemoOfficeSignsAreTheDoorSignsItPlaces) {
  // maps/demo-office's signs were placed by `floorcue signs place` (and checked on its
  // render.png): placing them again on the map without signs gives the same signs.
  SemanticMap map = demo_map();
  const std::vector<Sign> frozen = map.levels[0].signs;
  ASSERT_EQ(frozen.size(), 8U);
  map.levels[0].signs.clear();
  const SignPlacement p = place_door_signs(map, 0);
  ASSERT_EQ(p.placed.size(), frozen.size());
  for (size_t i = 0; i < frozen.size(); ++i) {  // the file keeps 6 decimals
    EXPECT_EQ(p.placed[i].id, frozen[i].id);
    EXPECT_EQ(p.placed[i].room_id, frozen[i].room_id);
    EXPECT_EQ(p.placed[i].text, frozen[i].text);
    EXPECT_NEAR((p.placed[i].position - frozen[i].position).norm(), 0.0, 1e-6) << i;
    EXPECT_NEAR(p.placed[i].facing_rad, frozen[i].facing_rad, 1e-6) << i;
  }
  EXPECT_TRUE(p.skipped.empty());
  // Nothing is placed twice: every named room has its sign now.
  map.levels[0].signs = p.placed;
  EXPECT_TRUE(place_door_signs(map, 0).placed.empty());
}

TEST(SignPlacement, EachSignHangsInTheCorridorBesideItsRoomsDoorAndIsReadOnlyFromOutside) {
  const SemanticMap map = demo_map();
  const Level& level = map.levels[0];
  const OccupancyGrid& grid = level.floor_plan.grid;
  for (const Sign& s : level.signs) {
    const Room* room = level.find_room(s.room_id);
    ASSERT_NE(room, nullptr);
    EXPECT_EQ(level.rooms_at(sign_front(s, grid.resolution_m_per_px())), std::vector<int>{1}) << room->name;
    // Within a metre of one of the room's doors.
    double nearest = 1e9;
    for (const Object& o : level.objects) {
      if (o.class_name == "door" && contains(room->region, o.rect.center() + Point2(0, o.rect.center().y() > 6 ? 0.2 : -0.2)))
        nearest = std::min(nearest, (o.rect.center() - s.position).norm());
    }
    EXPECT_LT(nearest, 1.0) << room->name;
    size_t from_corridor = 0;
    for (const size_t cell : readable_cells(grid, s, {})) {
      const int col = static_cast<int>(cell % static_cast<size_t>(grid.width_px()));
      const int row = static_cast<int>(cell / static_cast<size_t>(grid.width_px()));
      const std::vector<int> at = level.rooms_at(grid.cell_center(col, row));
      EXPECT_FALSE(!at.empty() && at[0] == room->id) << room->name << " reads its own sign from inside";
      from_corridor += (!at.empty() && at[0] == 1) ? 1 : 0;
    }
    EXPECT_GT(from_corridor, 2000U) << room->name;  // > 5 m2 of the corridor
  }
}

TEST(SignPlacement, ARoomWithoutADoorIsSkippedSayingWhy) {
  SemanticMap map = demo_map();
  map.levels[0].signs.clear();
  std::erase_if(map.levels[0].objects, [](const Object& o) { return o.id == 1; });  // Office 101's door
  const SignPlacement p = place_door_signs(map, 0);
  EXPECT_EQ(p.placed.size(), 7U);
  EXPECT_EQ(p.skipped, std::vector<std::string>{"Office 101: no door touches its region"});
}

}  // namespace
}  // namespace floorcue
