#include "core/map/room_segmentation.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "core/common/error.hpp"
#include "core/map/map_server.hpp"
#include "core/map/region_raster.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

constexpr double kRes = 0.05;

// Marks cells [col0, col1] x [row0, row1] (inclusive) free.
void carve(OccupancyGrid& g, int col0, int row0, int col1, int row1) {
  for (int r = row0; r <= row1; ++r) {
    for (int c = col0; c <= col1; ++c) g.set_value(c, r, 0);
  }
}

// Two 3 x 2 m rooms side by side (cols 1-60 and 64-123, rows 1-40) behind a 3-cell wall with
// a door of `door_px` cells (rows from 10) through it.
OccupancyGrid two_rooms(int door_px) {
  OccupancyGrid g(125, 42, kRes, {-2.0, 3.0}, 100);
  carve(g, 1, 1, 60, 40);
  carve(g, 64, 1, 123, 40);
  carve(g, 61, 10, 63, 10 + door_px - 1);
  return g;
}

// Label of every cell in [col0, col1] x [row0, row1], or -1 when they differ.
int uniform_label(const cv::Mat& labels, int col0, int row0, int col1, int row1) {
  const int l = labels.at<int>(row0, col0);
  for (int r = row0; r <= row1; ++r) {
    for (int c = col0; c <= col1; ++c) {
      if (labels.at<int>(r, c) != l) return -1;
    }
  }
  return l;
}

TEST(SegmentRooms, DoorSeparatesTwoRooms) {
  const OccupancyGrid g = two_rooms(18);  // 0.9 m door
  const RoomSegmentation seg = segment_rooms(g, {.door_width_m = 1.0});
  ASSERT_EQ(seg.rooms.size(), 2u);
  EXPECT_EQ(uniform_label(seg.labels, 1, 1, 60, 40), 1);
  EXPECT_EQ(uniform_label(seg.labels, 64, 1, 123, 40), 2);
  for (int r = 10; r < 28; ++r) {
    for (int c = 61; c <= 63; ++c)
      EXPECT_TRUE(seg.labels.at<int>(r, c) == 1 || seg.labels.at<int>(r, c) == 2);
  }
  EXPECT_EQ(seg.rooms[0].id, 1);
  EXPECT_EQ(seg.rooms[1].id, 2);
  EXPECT_EQ(seg.rooms[0].name, "");
  EXPECT_EQ(seg.rooms[0].category, "");
  // Walls stay unlabelled.
  EXPECT_EQ(seg.labels.at<int>(0, 0), 0);
  EXPECT_EQ(seg.labels.at<int>(5, 62), 0);
}

TEST(SegmentRooms, OpeningWiderThanTheDoorWidthJoinsTheRooms) {
  EXPECT_EQ(segment_rooms(two_rooms(22), {.door_width_m = 1.0}).rooms.size(), 1u);  // 1.1 m
  EXPECT_EQ(segment_rooms(two_rooms(22), {.door_width_m = 1.1}).rooms.size(), 2u);
  EXPECT_EQ(segment_rooms(two_rooms(20), {.door_width_m = 1.0}).rooms.size(), 2u);  // exactly 1.0 m
  EXPECT_EQ(segment_rooms(two_rooms(21), {.door_width_m = 1.0}).rooms.size(), 1u);
}

cv::Mat paint_rooms(const RoomSegmentation& seg, const OccupancyGrid& g) {
  std::vector<std::pair<int, Polygon>> polygons;
  for (const Room& r : seg.rooms) polygons.emplace_back(r.id, r.region);
  return rasterize_polygons(polygons, g);
}

TEST(SegmentRooms, RegionsAreTheOutlinesOfTheLabelledCells) {
  const OccupancyGrid g = two_rooms(18);
  const RoomSegmentation seg = segment_rooms(g, {.door_width_m = 1.0, .simplify_tolerance_m = 0.0});
  EXPECT_EQ(cv::countNonZero((paint_rooms(seg, g) != seg.labels) & (seg.labels != 0)), 0);
  // Room 1 covers its 60 x 40 cells and part of the door.
  const double area = signed_area(seg.rooms[0].region) / (kRes * kRes);
  EXPECT_GE(area, 60 * 40);
  EXPECT_LE(area, 60 * 40 + 3 * 18);
}

TEST(SegmentRooms, SimplifiedRegionsStayCloseToTheLabelledCells) {
  const OccupancyGrid g = two_rooms(18);
  const RoomSegmentation seg = segment_rooms(g, {.door_width_m = 1.0, .simplify_tolerance_m = 0.1});
  const int labelled = cv::countNonZero(seg.labels);
  EXPECT_LT(cv::countNonZero((paint_rooms(seg, g) != seg.labels) & (seg.labels != 0)), labelled / 100);
}

TEST(SegmentRooms, RoomSmallerThanTheMinimumAreaJoinsItsNeighbour) {
  OccupancyGrid g(100, 60, kRes, {0.0, 0.0}, 100);
  carve(g, 1, 1, 60, 40);    // a 3 x 2 m room
  carve(g, 62, 5, 85, 28);   // a 1.2 x 1.2 m closet (1.44 m2) ...
  carve(g, 61, 10, 61, 19);  // ... behind a 0.5 m door
  carve(g, 90, 50, 92, 52);  // an enclosed 0.15 x 0.15 m island
  const RoomSegmentation seg = segment_rooms(g, {.door_width_m = 1.0, .min_room_area_m2 = 2.0});
  ASSERT_EQ(seg.rooms.size(), 1u);
  EXPECT_EQ(uniform_label(seg.labels, 1, 1, 60, 40), 1);
  EXPECT_EQ(uniform_label(seg.labels, 62, 5, 85, 28), 1);
  EXPECT_EQ(uniform_label(seg.labels, 90, 50, 92, 52), 0);  // no neighbour to join
  EXPECT_EQ(segment_rooms(g, {.door_width_m = 1.0, .min_room_area_m2 = 1.0}).rooms.size(), 2u);
  EXPECT_EQ(segment_rooms(g, {.door_width_m = 1.0, .min_room_area_m2 = 0.0}).rooms.size(), 3u);
}

TEST(SegmentRooms, AreaNarrowerThanADoorEverywhereIsStillARoom) {
  OccupancyGrid g(100, 20, kRes, {0.0, 0.0}, 100);
  carve(g, 1, 1, 98, 16);  // a 4.9 x 0.8 m corridor on its own
  const RoomSegmentation seg = segment_rooms(g, {.door_width_m = 1.0, .min_room_area_m2 = 1.0});
  ASSERT_EQ(seg.rooms.size(), 1u);
  EXPECT_EQ(uniform_label(seg.labels, 1, 1, 98, 16), 1);
}

// A 6 x 2.5 m room with a 0.4 x 0.4 m pillar in it: the pillar leaves 0.9 m and 1.2 m gaps to
// the walls, no wider than doors, yet it stands free and must not cut the room in two.
TEST(SegmentRooms, PillarStandingFreeDoesNotSplitTheRoom) {
  OccupancyGrid g(124, 53, kRes, {0.0, 0.0}, 100);
  carve(g, 1, 1, 120, 50);
  for (int r = 19; r <= 26; ++r) {
    for (int c = 40; c <= 47; ++c) g.set_value(c, r, 100);
  }
  const RoomSegmentation seg = segment_rooms(g);
  ASSERT_EQ(seg.rooms.size(), 1u);
  EXPECT_EQ(seg.labels.at<int>(22, 43), 0);  // the pillar itself is no room
  EXPECT_EQ(seg.labels.at<int>(22, 10), 1);
  EXPECT_EQ(seg.labels.at<int>(22, 100), 1);

  // The same wall piece joined to the outer wall is a wall stub, which does separate.
  for (int r = 1; r < 19; ++r) {
    for (int c = 40; c <= 47; ++c) g.set_value(c, r, 100);
  }
  EXPECT_EQ(segment_rooms(g).rooms.size(), 2u);
}

// Two 4 x 5 m rooms behind a wall drawn as two strokes, as office plans draw walls with door
// gaps: one from the outer wall, one free-standing and 2 m long, with gaps of 0.9 m and 0.6 m.
// The free-standing stroke covers only 80 cells, but it is longer than a door width, which is
// what tells a wall from a pillar.
TEST(SegmentRooms, WallDrawnAsSeparateStrokesSeparatesRooms) {
  OccupancyGrid g(164, 102, kRes, {0.0, 0.0}, 100);
  carve(g, 1, 1, 162, 100);
  const auto stroke = [&](int row0, int row1) {
    for (int r = row0; r <= row1; ++r) {
      for (int c = 81; c <= 82; ++c) g.set_value(c, r, 100);
    }
  };
  stroke(1, 30);   // joined to the outer wall; gap rows 31-48
  stroke(49, 88);  // free-standing; gap rows 89-100
  const RoomSegmentation seg = segment_rooms(g);
  ASSERT_EQ(seg.rooms.size(), 2u);
  EXPECT_EQ(uniform_label(seg.labels, 1, 1, 70, 100), 1);
  EXPECT_EQ(uniform_label(seg.labels, 93, 1, 162, 100), 2);
  EXPECT_TRUE(seg.warnings.empty());
}

// Two 8 x 8 m halls joined by a 3 m opening, wider than the door width: both halls are more
// than a door width wider than the opening, so they are two rooms. 4 x 8 m halls behind the
// same opening are not (4 - 3 < 1.7 m): they stay one room.
TEST(SegmentRooms, WideOpeningBetweenMuchWiderHallsSeparatesThem) {
  const auto halls = [](int width_px) {
    OccupancyGrid g(2 * width_px + 5, 162, kRes, {0.0, 0.0}, 100);
    carve(g, 1, 1, width_px, 160);
    carve(g, width_px + 4, 1, 2 * width_px + 3, 160);
    carve(g, width_px + 1, 50, width_px + 3, 109);  // 60 cells = 3 m
    return g;
  };
  const RoomSegmentation seg = segment_rooms(halls(160));
  ASSERT_EQ(seg.rooms.size(), 2u);
  EXPECT_EQ(uniform_label(seg.labels, 1, 1, 160, 160), 1);
  EXPECT_EQ(uniform_label(seg.labels, 164, 1, 323, 160), 2);
  EXPECT_EQ(segment_rooms(halls(80)).rooms.size(), 1u);
}

// Where two 2.5 m corridors cross, the crossing is wider than the corridors (its inscribed
// circle has a diameter of 2.5 m x sqrt(2)), but by far less than a door width: one room.
TEST(SegmentRooms, CorridorCrossingIsNoRoomOfItsOwn) {
  OccupancyGrid g(302, 302, kRes, {0.0, 0.0}, 100);
  carve(g, 1, 126, 300, 175);
  carve(g, 126, 1, 175, 300);
  const RoomSegmentation seg = segment_rooms(g);
  EXPECT_EQ(seg.rooms.size(), 1u);
}

TEST(SegmentRooms, SingleRoomResultIsSaid) {
  const RoomSegmentation seg = segment_rooms(two_rooms(22), {.door_width_m = 1.0});
  ASSERT_EQ(seg.rooms.size(), 1u);
  ASSERT_EQ(seg.warnings.size(), 1u);
  EXPECT_EQ(seg.warnings[0].rule, "SEGMENT");
  EXPECT_NE(seg.warnings[0].message.find("one room"), std::string::npos) << seg.warnings[0].message;
  EXPECT_NE(seg.warnings[0].message.find("--door-width"), std::string::npos) << seg.warnings[0].message;
  EXPECT_TRUE(segment_rooms(two_rooms(18), {.door_width_m = 1.0}).warnings.empty());
}

TEST(SegmentRooms, EmptyGridGivesNoRooms) {
  EXPECT_TRUE(segment_rooms(OccupancyGrid()).rooms.empty());
  const RoomSegmentation walls_only = segment_rooms(OccupancyGrid(10, 10, kRes, {0.0, 0.0}, 100));
  EXPECT_TRUE(walls_only.rooms.empty());
  ASSERT_EQ(walls_only.warnings.size(), 1u);
  EXPECT_NE(walls_only.warnings[0].message.find("no free cells"), std::string::npos);
}

TEST(SegmentRooms, RejectsBadConfig) {
  const OccupancyGrid g = two_rooms(18);
  EXPECT_THROW((void)segment_rooms(g, {.door_width_m = 0.0}), Error);
  EXPECT_THROW((void)segment_rooms(g, {.door_width_m = 1.0, .min_room_area_m2 = -1.0}), Error);
  EXPECT_THROW(
      (void)segment_rooms(g, {.door_width_m = 1.0, .min_room_area_m2 = 1.0, .simplify_tolerance_m = -0.1}),
      Error);
}

TEST(BestMatchIou, CountsOnlyMaskedCells) {
  // reference: 1 1 2 2 ; candidate: 5 5 5 6 ; mask excludes the last cell.
  const cv::Mat ref = (cv::Mat_<int>(1, 4) << 1, 1, 2, 2);
  const cv::Mat cand = (cv::Mat_<int>(1, 4) << 5, 5, 5, 6);
  const cv::Mat mask = (cv::Mat_<uchar>(1, 4) << 1, 1, 1, 0);
  const auto m = best_match_iou(ref, cand, mask);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].best_label, 5);
  EXPECT_DOUBLE_EQ(m[0].iou, 2.0 / 3.0);
  EXPECT_EQ(m[1].best_label, 5);
  EXPECT_DOUBLE_EQ(m[1].iou, 1.0 / 3.0);
  EXPECT_EQ(m[1].reference_cells, 1);
}

// Agreement with the hand-made segmentation of the real JMap (docs/room-segmentation.md has
// the table and the command). Measured with the defaults: mean IoU 0.990, min 0.976.
TEST(SegmentRooms, AgreesWithTheHandMadeJMapSegmentation) {
  FLOORCUE_REQUIRE_SHARED_DATA("hsmcl-jmap");
  const auto dir = test::shared_data_dir() / "hsmcl-jmap";
  const MapServerParams params = load_map_server_yaml(dir / "JMap.yaml");
  const OccupancyGrid grid = load_occupancy_grid(dir / params.image, params);
  cv::Mat reference;
  cv::imread((dir / "roomseg.png").string(), cv::IMREAD_GRAYSCALE).convertTo(reference, CV_32S);
  const RoomSegmentation seg = segment_rooms(grid);
  const auto matches = best_match_iou(reference, seg.labels, free_cells(grid));
  ASSERT_EQ(matches.size(), 19u);
  double mean = 0.0;
  for (const RegionMatch& m : matches) {
    EXPECT_GE(m.iou, 0.95) << "hand-made room index " << m.reference_label - 1;
    mean += m.iou / static_cast<double>(matches.size());
  }
  EXPECT_GE(mean, 0.98);
}

}  // namespace
}  // namespace floorcue
