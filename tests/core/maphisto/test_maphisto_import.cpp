// Import of MAPhisto folders: the hand-made fixture with one of each defect
// (tests/data/maphisto/defects/README.md) and malformed inputs.
#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "core/common/error.hpp"
#include "core/map/maphisto.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

fs::path fixture() { return test::test_data_dir() / "maphisto" / "defects"; }

struct ExpectedWarning {
  const char* pointer;
  int line;  // counted by hand in tests/data/maphisto/defects/floor.config
  const char* says;
};

TEST(MaphistoImport, ReportsEveryDefectOfTheFixtureWithItsLine) {
  const MaphistoImport im = import_maphisto(fixture());
  const ExpectedWarning expected[] = {
      {"/map/free_thresh", 11,
       "map block says free_thresh 0.196 but plan.yaml says 0.25; using the map block"},
      {"/rooms/0/objects/0/position", 23, "inverted rectangle [15, 8, 5, 4]"},
      {"/rooms/1/objects/3/position", 37, "rectangle [37, 2, 41, 4] reaches outside the 40 x 30 px image"},
      {"/rooms/1/id", 32, "room id 0 is already used by rooms[0] (/rooms/0); rooms[1] gets id 6"},
      {"/rooms/0", 18, "(value 1) has 2 pieces and 0 holes"},
      {"/rooms/1", 29, "(value 2) has 1 piece and 1 hole"},
      {"/roomSeg", 3, "16 pixels of roomseg have value 7 but there is no room 6"},
      {"/rooms/2", 40, "roomseg has no pixels with value 3: this room has no region"},
      {"/rooms/0/objects/3", 26,
       "sink [25, 20, 27, 22] is listed in rooms[0] but covers none of its roomseg pixels"},
      {"/rooms/1/objects/0", 34,
       "listed in rooms[0] (id 21) and rooms[1] (id 22); merged into one object with id 21"},
      {"/rooms/1/objects/2/id", 36,
       "object id 11 is already used by the table [5, 4, 15, 8] (/rooms/0/objects/0); the table [30, 4, 36, "
       "9] gets "
       "id 41"},
  };
  ASSERT_EQ(im.warnings.size(), std::size(expected));
  for (size_t i = 0; i < std::size(expected); ++i) {
    const Diagnostic& d = im.warnings[i];
    SCOPED_TRACE(d.message);
    EXPECT_EQ(d.rule, "IMPORT");
    EXPECT_EQ(d.severity, Severity::kWarning);
    EXPECT_EQ(d.where.file, (fixture() / "floor.config").string());
    EXPECT_EQ(d.where.pointer, expected[i].pointer);
    EXPECT_EQ(d.where.line, expected[i].line);
    EXPECT_NE(d.message.find(expected[i].says), std::string::npos);
  }
}

TEST(MaphistoImport, RepairsTheFixtureWhereTheMeaningIsClear) {
  const MaphistoImport im = import_maphisto(fixture());
  const SemanticMap& m = im.map;
  EXPECT_EQ(m.name, "defects");
  ASSERT_EQ(m.levels.size(), 1U);
  const Level& l = m.levels[0];
  EXPECT_EQ(l.id, "ground");
  EXPECT_EQ(l.floor_plan.params.free_thresh, 0.196);  // the map block, not plan.yaml
  EXPECT_EQ(l.floor_plan.params.resolution_m_per_px, 0.1);
  EXPECT_EQ(l.floor_plan.image, (fixture() / "plan.png").lexically_normal().string());
  EXPECT_EQ(l.floor_plan.grid.width_px(), 40);

  ASSERT_EQ(m.classes.size(), 4U);
  EXPECT_EQ(m.classes[3].name, "people");
  EXPECT_TRUE(m.classes[3].dynamic);  // default_class_for: people = the paper's person
  EXPECT_FALSE(m.classes[1].dynamic);
  EXPECT_EQ(m.categories, default_categories());

  // Rooms sorted by id: "NotValid" -> unnamed; purpose -1 -> no category; duplicate id -> 6.
  ASSERT_EQ(l.rooms.size(), 3U);
  EXPECT_EQ(l.rooms[0].id, 0);
  EXPECT_EQ(l.rooms[0].name, "");
  EXPECT_EQ(l.rooms[0].category, "office");
  EXPECT_EQ(l.rooms[1].id, 5);
  EXPECT_EQ(l.rooms[1].name, "Store");
  EXPECT_EQ(l.rooms[1].category, "");
  EXPECT_TRUE(l.rooms[1].region.empty());
  EXPECT_EQ(l.rooms[2].id, 6);
  EXPECT_EQ(l.rooms[2].name, "Kitchen A");
  EXPECT_EQ(l.rooms[2].category, "kitchen");
  // Room 0: columns 1..19 x rows 1..28 = 532 px (its stray 2 x 2 piece dropped); room 6:
  // 18 x 28 px less the 16 px of value 7, its hole (the stray piece) filled = 488 px. 0.01 m2/px.
  EXPECT_NEAR(signed_area(l.rooms[0].region), 5.32, 1e-9);
  EXPECT_NEAR(signed_area(l.rooms[2].region), 4.88, 1e-9);
  const Rect box = bounding_box(l.rooms[0].region);
  EXPECT_NEAR(box.x_min_m, -0.9, 1e-12);
  EXPECT_NEAR(box.y_min_m, -1.9, 1e-12);
  EXPECT_NEAR(box.x_max_m, 1.0, 1e-12);
  EXPECT_NEAR(box.y_max_m, 0.9, 1e-12);

  // 8 listings -> 6 objects: both doors merged; the second table re-numbered.
  ASSERT_EQ(l.objects.size(), 6U);
  const int ids[] = {11, 12, 21, 30, 40, 41};
  for (size_t i = 0; i < 6; ++i) EXPECT_EQ(l.objects[i].id, ids[i]);
  const Object* table = l.find_object(11);
  EXPECT_EQ(table->class_name, "table");
  // [15, 8, 5, 4] read as columns 5..15, rows 4..8.
  EXPECT_NEAR(table->rect.x_min_m, -0.5, 1e-12);
  EXPECT_NEAR(table->rect.y_min_m, 0.1, 1e-12);
  EXPECT_NEAR(table->rect.x_max_m, 0.6, 1e-12);
  EXPECT_NEAR(table->rect.y_max_m, 0.6, 1e-12);
  const Object* door = l.find_object(21);
  EXPECT_EQ(door->class_name, "door");
  EXPECT_NEAR(door->rect.x_min_m, 0.7, 1e-12);  // column 17
  EXPECT_NEAR(door->rect.x_max_m, 1.4, 1e-12);  // after column 23
  EXPECT_EQ(l.find_object(41)->class_name, "table");
  EXPECT_EQ(l.find_object(22), nullptr);  // merged into 21
}

TEST(MaphistoImport, AcceptsTheFloorConfigFileAsWellAsItsFolder) {
  const MaphistoImport a = import_maphisto(fixture());
  const MaphistoImport b = import_maphisto(fixture() / "floor.config");
  EXPECT_EQ(a.map.levels[0].objects, b.map.levels[0].objects);
  EXPECT_EQ(a.map.levels[0].rooms, b.map.levels[0].rooms);
  EXPECT_EQ(a.warnings.size(), b.warnings.size());
}

}  // namespace
}  // namespace floorcue
