// Room segmentation on plans it was not tuned on: office plans of the room-segmentation
// benchmark of Bormann et al., "Room segmentation: survey, implementation, and analysis"
// (ICRA 2016), scored by the benchmark's rule (docs/room-segmentation.md), and a plan that is
// mostly unknown.
#include <algorithm>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/map/map_server.hpp"
#include "core/map/room_segmentation.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

struct PlanScore {
  RoomSegmentation seg;
  size_t scored_rooms = 0;  // ground-truth rooms of at least 1 m2
  double mean_iou = 0.0;    // their mean best IoU
};

// ../shared/data/ipa-rooms/NAME.png read as `floorcue new NAME.png --resolution 0.05` reads it;
// the ground truth's rooms are its connected white regions.
PlanScore score_ipa_plan(const std::string& name) {
  const auto dir = test::shared_data_dir() / "ipa-rooms";
  MapServerParams params;
  params.resolution_m_per_px = 0.05;
  const OccupancyGrid grid = load_occupancy_grid(dir / (name + ".png"), params);
  const cv::Mat truth = cv::imread((dir / (name + "_gt_segmentation.png")).string(), cv::IMREAD_COLOR);
  cv::Mat white;
  cv::inRange(truth, cv::Scalar(255, 255, 255), cv::Scalar(255, 255, 255), white);
  cv::Mat reference;
  cv::connectedComponents(white, reference, 4, CV_32S);
  PlanScore s{segment_rooms(grid)};
  for (const RegionMatch& m : best_match_iou(reference, s.seg.labels, free_cells(grid))) {
    if (m.reference_cells * 0.05 * 0.05 < 1.0) continue;
    s.mean_iou += m.iou;
    ++s.scored_rooms;
  }
  s.mean_iou /= static_cast<double>(std::max<size_t>(s.scored_rooms, 1));
  return s;
}

// Thin grey walls, doors of 0.9 to 1.2 m, and rooms joined to a big one by openings of 2.5 and
// 3.5 m, which the ground truth closes. Measured: 27 rooms, mean IoU 0.992.
TEST(SegmentRooms, AgreesWithTheGroundTruthOfIpaOfficeA) {
  FLOORCUE_REQUIRE_SHARED_DATA("ipa-rooms");
  const PlanScore s = score_ipa_plan("office_a");
  EXPECT_EQ(s.scored_rooms, 27u);
  EXPECT_GE(s.seg.rooms.size(), 25u);
  EXPECT_LE(s.seg.rooms.size(), 30u);
  EXPECT_GE(s.mean_iou, 0.95);
}

// 62 % of the plan is unknown grey (178) around the building; its walls are dashed strokes.
// It once came out as one room (IoU 0.03): the strokes were taken for pillars. Measured: 34
// rooms, mean IoU 0.964.
TEST(SegmentRooms, SplitsIpaOfficeEWithItsUnknownBackgroundIntoItsRooms) {
  FLOORCUE_REQUIRE_SHARED_DATA("ipa-rooms");
  const PlanScore s = score_ipa_plan("office_e");
  EXPECT_EQ(s.scored_rooms, 32u);
  EXPECT_GE(s.seg.rooms.size(), 28u);
  EXPECT_LE(s.seg.rooms.size(), 38u);
  EXPECT_GE(s.mean_iou, 0.95);
  ASSERT_EQ(s.seg.warnings.size(), 1u);
  EXPECT_NE(s.seg.warnings[0].message.find("62 % of the floor plan is unknown"), std::string::npos)
      << s.seg.warnings[0].message;
}

// Three 4 x 4 m rooms behind 0.9 m doors in a grid that is unknown everywhere else (70 %).
TEST(SegmentRooms, MostlyUnknownPlanSegmentsItsFreeSpaceAndSaysSo) {
  OccupancyGrid g(300, 200, 0.05, {0.0, 0.0}, -1);
  for (int r = 40; r <= 122; ++r) {
    for (int c = 20; c <= 266; ++c) g.set_value(c, r, 100);
  }
  for (int room = 0; room < 3; ++room) {
    for (int r = 41; r <= 120; ++r) {
      for (int c = 21 + 82 * room; c <= 100 + 82 * room; ++c) g.set_value(c, r, 0);
    }
  }
  for (int door = 1; door < 3; ++door) {
    for (int r = 60; r < 78; ++r) {
      for (int c = 19 + 82 * door; c <= 20 + 82 * door; ++c) g.set_value(c, r, 0);
    }
  }
  const RoomSegmentation seg = segment_rooms(g);
  EXPECT_EQ(seg.rooms.size(), 3u);
  ASSERT_EQ(seg.warnings.size(), 1u);
  const std::string& m = seg.warnings[0].message;
  EXPECT_NE(m.find("66 % of the floor plan is unknown"), std::string::npos) << m;
  EXPECT_NE(m.find("only the free space (32 %, 48 m2) was segmented, into 3 rooms"), std::string::npos) << m;
}

}  // namespace
}  // namespace floorcue
