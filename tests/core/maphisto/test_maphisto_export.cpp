// Export of a level as a MAPhisto folder: the files hsmcl loads, in its form, and
// import -> export -> import losing nothing the format holds.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/common/error.hpp"
#include "core/map/maphisto.hpp"
#include "tests/core/maphisto/maphisto_test_util.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

fs::path defects_fixture() { return test::test_data_dir() / "maphisto" / "defects"; }

cv::Mat read_grey(const fs::path& p) {
  cv::Mat m = cv::imread(p.string(), cv::IMREAD_UNCHANGED);
  EXPECT_FALSE(m.empty()) << p;
  return m;
}

int count_in(const cv::Mat& m, int value, const PixelRect& px) {
  int n = 0;
  for (int y = px[1]; y <= px[3]; ++y)
    for (int x = px[0]; x <= px[2]; ++x) n += m.at<uint8_t>(y, x) == value ? 1 : 0;
  return n;
}

TEST(MaphistoExport, WritesTheFilesHsmclLoads) {
  const MaphistoImport im = import_maphisto(defects_fixture());
  TempDir out;
  const Diagnostics notes = export_maphisto(im.map, 0, out.path());
  for (const char* f : {"floor.config", "roomseg.png", "plan.png", "plan.yaml", "SemMaps/sink.png",
                        "SemMaps/door.png", "SemMaps/table.png", "SemMaps/people.png"}) {
    EXPECT_TRUE(fs::is_regular_file(out / f)) << f;
  }
  // The floor plan is the original file, byte for byte.
  EXPECT_EQ(test::read_text(out / "plan.png"), test::read_text(defects_fixture() / "plan.png"));
  // Room 5 ("Store") has no region: the only warning.
  ASSERT_EQ(notes.size(), 1U);
  EXPECT_EQ(notes[0].room_id, 5);
}

TEST(MaphistoExport, ClassMasksAreGreyImagesWith255OnTheObjectsPixels) {
  const MaphistoImport im = import_maphisto(defects_fixture());
  TempDir out;
  (void)export_maphisto(im.map, 0, out.path());
  const cv::Mat table = read_grey(out / "SemMaps" / "table.png");
  ASSERT_EQ(table.type(), CV_8UC1);  // SemanticVisibility reads cv::imread(path, 0)
  ASSERT_EQ(table.size(), cv::Size(40, 30));
  // Tables [5, 4, 15, 8] (11 x 5 px) and [30, 4, 36, 9] (7 x 6 px), inclusive, nothing else.
  EXPECT_EQ(cv::countNonZero(table), 55 + 42);
  EXPECT_EQ(count_in(table, 255, {5, 4, 15, 8}), 55);
  EXPECT_EQ(count_in(table, 255, {30, 4, 36, 9}), 42);
  // People [37, 2, 41, 4] is clipped to the image: columns 37..39.
  EXPECT_EQ(cv::countNonZero(read_grey(out / "SemMaps" / "people.png")), 9);
  // Two doors, the merged one once: 7 x 8 + 5 x 3 px.
  EXPECT_EQ(cv::countNonZero(read_grey(out / "SemMaps" / "door.png")), 56 + 15);
}

TEST(MaphistoExport, RoomsegHoldsIndexPlusOneOfRoomsSortedById) {
  const MaphistoImport im = import_maphisto(defects_fixture());
  TempDir out;
  (void)export_maphisto(im.map, 0, out.path());
  const cv::Mat seg = read_grey(out / "roomseg.png");
  ASSERT_EQ(seg.type(), CV_8UC1);
  // rooms[0] = id 0 -> 1, rooms[1] = id 5 (no region), rooms[2] = id 6 -> 3.
  EXPECT_EQ(count_in(seg, 1, {1, 1, 19, 28}), 19 * 28);
  EXPECT_EQ(cv::countNonZero(seg == 1), 19 * 28);  // the stray piece is gone
  EXPECT_EQ(cv::countNonZero(seg == 2), 0);
  EXPECT_EQ(cv::countNonZero(seg == 3), 488);         // the hole is filled
  EXPECT_EQ(count_in(seg, 0, {35, 25, 38, 28}), 16);  // value 7 had no room
}

TEST(MaphistoExport, FloorConfigListsObjectsInEveryRoomTheyOverlap) {
  const MaphistoImport im = import_maphisto(defects_fixture());
  TempDir out;
  (void)export_maphisto(im.map, 0, out.path());
  const auto doc = nlohmann::json::parse(test::read_text(out / "floor.config"));
  EXPECT_EQ(doc["name"], "ground");
  EXPECT_EQ(doc["roomSeg"], "roomseg.png");
  EXPECT_EQ(doc["map"]["type"], "GMap");
  EXPECT_EQ(doc["map"]["image"], "plan.png");
  EXPECT_EQ(doc["map"]["free_thresh"], 0.196);
  EXPECT_EQ(doc["semantic"]["classes"], nlohmann::json({"sink", "door", "table", "people"}));
  const auto& rooms = doc["rooms"];
  ASSERT_EQ(rooms.size(), 3U);
  EXPECT_EQ(rooms[0]["name"], "NotValid");
  EXPECT_EQ(rooms[0]["purpose"], 0);
  EXPECT_EQ(rooms[1]["purpose"], -1);  // no category
  EXPECT_EQ(rooms[2]["id"], 6);
  const auto ids = [](const nlohmann::json& room) {
    std::vector<int> v;
    for (const auto& o : room["objects"]) v.push_back(o["id"]);
    return v;
  };
  // Doors 21 and 30 in both rooms; the sink 12, listed in rooms[0] by hand, lies in room 6.
  EXPECT_EQ(ids(rooms[0]), (std::vector<int>{11, 21, 30}));
  EXPECT_TRUE(ids(rooms[1]).empty());
  EXPECT_EQ(ids(rooms[2]), (std::vector<int>{12, 21, 30, 40, 41}));
  EXPECT_EQ(rooms[0]["objects"][0]["position"], nlohmann::json({5, 4, 15, 8}));
  EXPECT_EQ(rooms[0]["objects"][0]["semLabel"], 2);
}

TEST(MaphistoExport, ReimportOfTheFixtureKeepsEverythingAndOnlyTheRealDefectsRemain) {
  const MaphistoImport first = import_maphisto(defects_fixture());
  TempDir out;
  (void)export_maphisto(first.map, 0, out.path());
  const MaphistoImport second = import_maphisto(out.path());
  test::expect_same_in_maphisto(first.map, second.map);
  // Left: people reaching past the image, and room 5 without pixels. Both real.
  ASSERT_EQ(second.warnings.size(), 2U);
  EXPECT_EQ(second.warnings[0].where.pointer, "/rooms/2/objects/3/position");
  EXPECT_EQ(second.warnings[1].where.pointer, "/rooms/1");
}

TEST(MaphistoExport, ObjectInNoRoomGoesToTheNearestRoom) {
  MaphistoImport im = import_maphisto(defects_fixture());
  Level& l = im.map.levels[0];
  // On the wall row 29 under room 0 (columns 3..4): no roomseg pixel, nearest is value 1.
  l.objects.push_back({99, "sink", maphisto_pixels_to_world({3, 29, 4, 29}, l.floor_plan.grid)});
  TempDir out;
  const Diagnostics notes = export_maphisto(im.map, 0, out.path());
  const auto it =
      std::find_if(notes.begin(), notes.end(), [](const Diagnostic& d) { return d.object_id == 99; });
  ASSERT_NE(it, notes.end());
  EXPECT_EQ(it->severity, Severity::kInfo);
  EXPECT_EQ(it->room_id, 0);
  const auto doc = nlohmann::json::parse(test::read_text(out / "floor.config"));
  EXPECT_EQ(doc["rooms"][0]["objects"].back()["id"], 99);
}

TEST(MaphistoExport, RectanglesOffThePixelGridAreSnapped) {
  MaphistoImport im = import_maphisto(defects_fixture());
  Level& l = im.map.levels[0];
  l.objects.push_back({98, "table", {-0.46, 0.14, 0.56, 0.64}});  // 0.04 m off [5, 4, 15, 8]
  l.objects.erase(l.objects.begin());                             // table 11 had those pixels
  TempDir out;
  const Diagnostics notes = export_maphisto(im.map, 0, out.path());
  EXPECT_TRUE(std::any_of(notes.begin(), notes.end(), [](const Diagnostic& d) {
    return d.message.find("1 object rectangles were snapped to whole pixels") != std::string::npos;
  }));
  const MaphistoImport back = import_maphisto(out.path());
  const Object* o = back.map.levels[0].find_object(98);
  ASSERT_NE(o, nullptr);
  EXPECT_EQ(o->rect, maphisto_pixels_to_world({5, 4, 15, 8}, l.floor_plan.grid));
}

TEST(MaphistoExport, RefusesWhatTheFormatCannotHold) {
  const MaphistoImport im = import_maphisto(defects_fixture());
  TempDir out;
  {
    SemanticMap m = im.map;
    m.levels[0].objects[0].class_name = "unicorn";
    EXPECT_THROW((void)export_maphisto(m, 0, out.path()), Error);
  }
  {
    SemanticMap m = im.map;
    m.levels[0].rooms[0].category = "garage";
    EXPECT_THROW((void)export_maphisto(m, 0, out.path()), Error);
  }
  {
    SemanticMap m = im.map;
    m.levels[0].rooms.clear();
    EXPECT_THROW((void)export_maphisto(m, 0, out.path()), Error);
  }
  EXPECT_THROW((void)export_maphisto(im.map, 1, out.path()), Error);
  EXPECT_FALSE(fs::exists(out / "floor.config"));
}

}  // namespace
}  // namespace floorcue
