// The real JMap of PRBonn/hsmcl (../shared/data/hsmcl-jmap): its counts, each defect the
// import reports (checked by hand against floor.config and the images), and the round trip.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/map/maphisto.hpp"
#include "core/map/region_raster.hpp"
#include "tests/core/maphisto/maphisto_test_util.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

namespace fs = std::filesystem;

fs::path jmap() { return test::shared_data_dir() / "hsmcl-jmap"; }

TEST(MaphistoJMap, HasTheRoomsClassesCategoriesAndObjectsOfThePaper) {
  FLOORCUE_REQUIRE_SHARED_DATA("hsmcl-jmap");
  const MaphistoImport im = import_maphisto(jmap());
  const SemanticMap& m = im.map;
  EXPECT_EQ(m.classes.size(), 14U);
  EXPECT_EQ(m.categories, (std::vector<std::string>{"office", "corridor", "kitchen", "reception"}));
  ASSERT_EQ(m.levels.size(), 1U);
  const Level& l = m.levels[0];
  EXPECT_EQ(l.id, "0");
  EXPECT_EQ(l.floor_plan.grid.width_px(), 521);
  EXPECT_EQ(l.floor_plan.grid.height_px(), 551);
  ASSERT_EQ(l.rooms.size(), 19U);
  // 153 listings; 20 doors are listed in both rooms they join -> 133 objects.
  EXPECT_EQ(l.objects.size(), 133U);
  std::map<std::string, int> by_class;
  for (const Object& o : l.objects) ++by_class[o.class_name];
  EXPECT_EQ(by_class["door"], 30);  // 50 door listings, 20 of them repeats
  EXPECT_EQ(by_class["table"], 32);
  std::map<std::string, int> by_category;
  int unnamed = 0;
  for (const Room& r : l.rooms) {
    ++by_category[r.category];
    unnamed += r.name.empty() ? 1 : 0;
    EXPECT_GT(r.region.size(), 3U) << r.id;  // every room has roomseg pixels
  }
  EXPECT_EQ(by_category,
            (std::map<std::string, int>{{"office", 14}, {"corridor", 3}, {"kitchen", 1}, {"reception", 1}}));
  EXPECT_EQ(unnamed, 9);  // "NotValid"
  EXPECT_EQ(l.find_room(10)->name, "Room 10");
  EXPECT_EQ(l.find_room(10)->category, "kitchen");
  EXPECT_EQ(l.find_room(17)->category, "reception");
  // hsmcl's dynamic classes (notes/reference-implementation.md): cardboard, chair, people.
  std::set<std::string> dynamic;
  for (const ObjectClass& c : m.classes)
    if (c.dynamic) dynamic.insert(c.name);
  EXPECT_EQ(dynamic, (std::set<std::string>{"cardboard", "chair", "people"}));
}

TEST(MaphistoJMap, RectanglesCoverThePixelsUpToTheWalls) {
  FLOORCUE_REQUIRE_SHARED_DATA("hsmcl-jmap");
  const MaphistoImport im = import_maphisto(jmap());
  const Level& l = im.map.levels[0];
  const OccupancyGrid& g = l.floor_plan.grid;
  // rooms[6] lists a whiteboard [427, 381, 450, 389] hung on the wall in row 390:
  // x = -13.9155 + 0.05 * [427, 451), y = -24.59537 + 0.05 * [551 - 390, 551 - 381).
  const auto it = std::find_if(l.objects.begin(), l.objects.end(), [](const Object& o) {
    return o.class_name == "whiteboard" && std::abs(o.rect.x_min_m - 7.4345) < 1e-9;
  });
  ASSERT_NE(it, l.objects.end());
  EXPECT_NEAR(it->rect.x_max_m, 8.6345, 1e-9);
  EXPECT_NEAR(it->rect.y_min_m, -16.54537, 1e-9);
  EXPECT_NEAR(it->rect.y_max_m, -16.09537, 1e-9);
  // Just inside its bottom edge the cells are free; just outside is the wall.
  for (double x = it->rect.x_min_m + 0.025; x < it->rect.x_max_m; x += 0.05) {
    const Eigen::Vector2i in = g.world_to_cell({x, it->rect.y_min_m + 0.025});
    const Eigen::Vector2i out = g.world_to_cell({x, it->rect.y_min_m - 0.025});
    EXPECT_EQ(g.state(in.x(), in.y()), CellState::kFree);
    EXPECT_EQ(g.state(out.x(), out.y()), CellState::kOccupied);
  }
}

struct MergedDoor {
  const char* pointer;  // the second listing, which the import reports
  int first_room, first_id, second_room, second_id;
};

TEST(MaphistoJMap, ReportsEachDefectAndEachIsReal) {
  FLOORCUE_REQUIRE_SHARED_DATA("hsmcl-jmap");
  const MaphistoImport im = import_maphisto(jmap());
  // Checked by hand with python on floor.config: these 20 door rectangles appear, identical
  // (same semLabel 1, same position), in the two rooms they join, under two different random
  // ids (Maphisto draws a fresh id per room). roomseg.png confirms each overlaps both rooms'
  // labels (e.g. [285, 456, 294, 469] straddles the wall in columns 289-290 between rooms 1
  // and 2). One object each; the first listing's id is kept.
  const MergedDoor merged[] = {
      {"/rooms/2/objects/0", 1, 6017, 2, 5390},    {"/rooms/3/objects/1", 2, 6854, 3, 5270},
      {"/rooms/4/objects/0", 3, 6276, 4, 5347},    {"/rooms/4/objects/1", 0, 7995, 4, 2746},
      {"/rooms/4/objects/2", 1, 4465, 4, 8149},    {"/rooms/4/objects/3", 2, 6014, 4, 4538},
      {"/rooms/5/objects/1", 4, 5588, 5, 4616},    {"/rooms/11/objects/1", 10, 795, 11, 3269},
      {"/rooms/11/objects/2", 8, 9578, 11, 6441},  {"/rooms/12/objects/0", 7, 4039, 12, 1404},
      {"/rooms/13/objects/0", 8, 7542, 13, 7415},  {"/rooms/13/objects/1", 9, 6218, 13, 1754},
      {"/rooms/13/objects/2", 10, 2086, 13, 2321}, {"/rooms/13/objects/3", 11, 2239, 13, 3534},
      {"/rooms/13/objects/4", 12, 9178, 13, 8076}, {"/rooms/14/objects/1", 13, 6110, 14, 8569},
      {"/rooms/15/objects/1", 13, 8534, 15, 3169}, {"/rooms/17/objects/1", 13, 2312, 17, 998},
      {"/rooms/17/objects/3", 16, 9017, 17, 790},  {"/rooms/18/objects/0", 17, 767, 18, 6545},
  };
  ASSERT_EQ(im.warnings.size(), std::size(merged) + 1) << [&] {
    std::string all;
    for (const Diagnostic& d : im.warnings) all += d.where.to_string() + ": " + d.message + "\n";
    return all;
  }();
  std::map<std::string, const Diagnostic*> by_pointer;
  for (const Diagnostic& d : im.warnings) {
    EXPECT_EQ(d.rule, "IMPORT");
    EXPECT_GT(d.where.line, 0);
    by_pointer[d.where.pointer] = &d;
  }
  for (const MergedDoor& m : merged) {
    ASSERT_TRUE(by_pointer.count(m.pointer)) << m.pointer;
    const std::string want = "rooms[" + std::to_string(m.first_room) + "] (id " + std::to_string(m.first_id) +
                             ") and rooms[" + std::to_string(m.second_room) + "] (id " +
                             std::to_string(m.second_id) + "); merged into one object with id " +
                             std::to_string(m.first_id);
    EXPECT_NE(by_pointer[m.pointer]->message.find(want), std::string::npos) << by_pointer[m.pointer]->message;
    EXPECT_NE(im.map.levels[0].find_object(m.first_id), nullptr);
    EXPECT_EQ(im.map.levels[0].find_object(m.second_id), nullptr);
  }
  // Id 4085 is both a sofa [412, 253, 441, 270] in rooms[10] (line 995) and an extinguisher
  // [450, 106, 457, 113] in rooms[13] (line 1346): two different objects. The extinguisher,
  // listed later, gets the next id above the largest (9977).
  ASSERT_TRUE(by_pointer.count("/rooms/13/objects/13/id"));
  const Diagnostic& dup = *by_pointer["/rooms/13/objects/13/id"];
  EXPECT_EQ(dup.where.line, 1346);
  EXPECT_NE(dup.message.find("object id 4085 is already used by the sofa [412, 253, 441, 270] "
                             "(/rooms/10/objects/6); the extinguisher [450, 106, 457, 113] gets id 9978"),
            std::string::npos)
      << dup.message;
  EXPECT_EQ(im.map.levels[0].find_object(4085)->class_name, "sofa");
  EXPECT_EQ(im.map.levels[0].find_object(9978)->class_name, "extinguisher");
}

TEST(MaphistoJMap, RoomRegionsAreExactlyTheRoomsegPixels) {
  FLOORCUE_REQUIRE_SHARED_DATA("hsmcl-jmap");
  const MaphistoImport im = import_maphisto(jmap());
  const Level& l = im.map.levels[0];
  std::vector<std::pair<int, Polygon>> regions;
  for (const Room& r : l.rooms) regions.emplace_back(r.id + 1, r.region);  // ids 0..18 = indices
  const cv::Mat painted = rasterize_polygons(regions, l.floor_plan.grid);
  cv::Mat seg = cv::imread((jmap() / "roomseg.png").string(), cv::IMREAD_GRAYSCALE);
  seg.convertTo(seg, CV_32S);
  EXPECT_EQ(cv::countNonZero(painted != seg), 0);
}

TEST(MaphistoJMap, ImportExportImportIsLossless) {
  FLOORCUE_REQUIRE_SHARED_DATA("hsmcl-jmap");
  const MaphistoImport first = import_maphisto(jmap());
  test::TempDir a, b;
  const Diagnostics notes = export_maphisto(first.map, 0, a.path());
  EXPECT_TRUE(notes.empty()) << notes.front().message;
  const MaphistoImport second = import_maphisto(a.path());
  EXPECT_TRUE(second.warnings.empty()) << second.warnings.front().message;
  test::expect_same_in_maphisto(first.map, second.map);
  // And the folder is a fixed point: exporting the re-import writes the same files.
  (void)export_maphisto(second.map, 0, b.path());
  for (const char* f : {"floor.config", "roomseg.png", "JMap.png", "JMap.yaml", "SemMaps/door.png"}) {
    EXPECT_EQ(test::read_text(a / f), test::read_text(b / f)) << f;
  }
  // The floor plan, roomseg and YAML are the originals, byte for byte or value for value.
  EXPECT_EQ(test::read_text(a / "JMap.png"), test::read_text(jmap() / "JMap.png"));
  const cv::Mat seg_a = cv::imread((a / "roomseg.png").string(), cv::IMREAD_UNCHANGED);
  const cv::Mat seg_0 = cv::imread((jmap() / "roomseg.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(cv::countNonZero(seg_a != seg_0), 0);
}

TEST(MaphistoJMap, ExportListsEachDoorInBothRoomsItJoins) {
  FLOORCUE_REQUIRE_SHARED_DATA("hsmcl-jmap");
  const MaphistoImport im = import_maphisto(jmap());
  test::TempDir out;
  (void)export_maphisto(im.map, 0, out.path());
  const auto doc = nlohmann::json::parse(test::read_text(out / "floor.config"));
  std::map<int, int> listings;  // object id -> rooms listing it
  size_t total = 0;
  for (const auto& room : doc["rooms"]) {
    for (const auto& o : room["objects"]) ++listings[o["id"].get<int>()];
    total += room["objects"].size();
  }
  EXPECT_EQ(listings.size(), 133U);
  // Each of the 20 merged doors is listed twice again (geometrically, from roomseg).
  for (const int id : {6017, 6854, 6276, 7995, 4465, 6014, 5588, 795,  9578, 4039,
                       7542, 6218, 2086, 2239, 9178, 6110, 8534, 2312, 9017, 767}) {
    EXPECT_GE(listings[id], 2) << id;
  }
  EXPECT_GE(total, 153U);
}

}  // namespace
}  // namespace floorcue
