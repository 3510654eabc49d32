#include "core/cad/cad_raster.hpp"

#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "core/cad/cad_doors.hpp"
#include "core/cad/cad_floor.hpp"
#include "core/common/error.hpp"

namespace floorcue {
namespace {

// Cells by (column, up-row): up-row 0 is the BOTTOM row, so that expectations read like the
// drawing's coordinates. A 10 x 10 frame of 1 m cells with its origin at (0, 0) puts cell (i, j)
// at [i, i+1) x [j, j+1) metres.
using Cells = std::set<std::pair<int, int>>;

OccupancyGrid unit_frame(int w = 10, int h = 10) { return OccupancyGrid(w, h, 1.0, {0.0, 0.0}, -1); }

Cells marked(const cv::Mat& mask) {
  Cells cells;
  for (int r = 0; r < mask.rows; ++r)
    for (int c = 0; c < mask.cols; ++c)
      if (mask.at<uint8_t>(r, c) != 0) cells.insert({c, mask.rows - 1 - r});
  return cells;
}

Cells block(int i0, int i1, int j0, int j1) {  // inclusive
  Cells cells;
  for (int i = i0; i <= i1; ++i)
    for (int j = j0; j <= j1; ++j) cells.insert({i, j});
  return cells;
}

TEST(MakeCadFrame, AddsTheMarginAndSnapsTheOriginToTheResolution) {
  const OccupancyGrid f = make_cad_frame({0.0, 0.0, 10.0, 6.0}, 0.1, 1.0, 1'000'000);
  EXPECT_NEAR(f.origin_m().x(), -1.0, 1e-12);
  EXPECT_NEAR(f.origin_m().y(), -1.0, 1e-12);
  EXPECT_EQ(f.width_px(), 120);
  EXPECT_EQ(f.height_px(), 80);
  // -0.1 - 1.0 = -1.1 is a whole number of cells; 10.13 + 1 rounds up to 11.2.
  const OccupancyGrid g = make_cad_frame({-0.1, -0.1, 10.13, 6.1}, 0.1, 1.0, 1'000'000);
  EXPECT_NEAR(g.origin_m().x(), -1.1, 1e-12);
  EXPECT_EQ(g.width_px(), 123);
  EXPECT_EQ(g.height_px(), 82);
}

TEST(MakeCadFrame, RefusesHugeGridsSayingWhatToChange) {
  try {
    (void)make_cad_frame({0.0, 0.0, 10000.0, 10000.0}, 0.05, 1.0, 100'000'000);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--resolution"), std::string::npos) << e.what();
  }
}

TEST(CellPainter, HairlineMarksTheCellsItCrossesButNotTheOneItsEndTouches) {
  const OccupancyGrid f = unit_frame();
  cv::Mat mask;
  CellPainter p(f, mask);
  p.line({{1.5, 2.5}, {4.0, 2.5}});  // ends on the edge between cells 3 and 4
  EXPECT_EQ(marked(mask), block(1, 3, 2, 2));
}

TEST(CellPainter, DiagonalThroughCornersIsEightConnectedAndStillClosesARoom) {
  const OccupancyGrid f = unit_frame();
  cv::Mat mask;
  CellPainter p(f, mask);
  p.line({{0.5, 0.5}, {3.5, 3.5}});
  EXPECT_EQ(marked(mask), (Cells{{0, 0}, {1, 1}, {2, 2}, {3, 3}}));
  // A diamond of diagonal hairlines: a 4-connected fill from the border never gets inside.
  cv::Mat diamond;
  CellPainter d(f, diamond);
  d.line({{5.5, 1.5}, {8.5, 4.5}, {5.5, 7.5}, {2.5, 4.5}, {5.5, 1.5}});
  const cv::Mat outside = outside_cells(diamond, cv::Mat());
  EXPECT_EQ(outside.at<uint8_t>(10 - 1 - 4, 5), 0);  // the centre cell (5, 4)
  EXPECT_EQ(outside.at<uint8_t>(0, 0), 255);
}

TEST(CellPainter, WideLineMarksCentresWithinHalfItsWidthWithFlatEnds) {
  const OccupancyGrid f = unit_frame();
  cv::Mat mask;
  CellPainter p(f, mask);
  p.line({{2.0, 5.0}, {7.0, 5.0}}, 2.0);  // band y 4..6, x 2..7: centres 4.5, 5.5 and 2.5..6.5
  EXPECT_EQ(marked(mask), block(2, 6, 4, 5));
}

TEST(CellPainter, WidePolylineGetsARoundJoinAtItsCorner) {
  const OccupancyGrid f = unit_frame();
  cv::Mat mask;
  CellPainter p(f, mask);
  p.line({{2.0, 2.0}, {6.0, 2.0}, {6.0, 6.0}}, 2.0);
  Cells expected = block(2, 5, 1, 2);       // first segment: x 2..6, y 1..3
  const Cells second = block(5, 6, 2, 5);   // second: x 5..7, y 2..6
  expected.insert(second.begin(), second.end());
  expected.insert({6, 1});  // only the join (centre (6.5, 1.5) is 0.71 from the corner) covers it
  EXPECT_EQ(marked(mask), expected);
}

TEST(CellPainter, AreaUsesTheCentreRuleWithHolesAndNoOutlineOnCellLines) {
  const OccupancyGrid f = unit_frame();
  cv::Mat mask;
  CellPainter p(f, mask);
  p.area({{{1, 1}, {8, 1}, {8, 8}, {1, 8}}, {{3, 3}, {6, 3}, {6, 6}, {3, 6}}});
  Cells expected = block(1, 7, 1, 7);
  for (const auto& c : block(3, 5, 3, 5)) expected.erase(c);
  EXPECT_EQ(marked(mask), expected);
}

TEST(CellPainter, SliverAreaWithNoCentreInsideStillMarksTheCellsItsEdgesCross) {
  const OccupancyGrid f = unit_frame();
  cv::Mat mask;
  CellPainter p(f, mask);
  p.area({{{2.1, 2.1}, {2.4, 2.1}, {2.4, 2.4}}});
  EXPECT_EQ(marked(mask), (Cells{{2, 2}}));
}

TEST(CellPainter, KeepsGeometryOnACellLineOnOneSideDespiteRounding) {
  // 0.3 m / 0.1 m is 2.9999999999999996 in doubles: the hairline must still mark up-row 3.
  const OccupancyGrid f(20, 20, 0.1, {0.0, 0.0});
  cv::Mat mask;
  CellPainter p(f, mask);
  p.line({{0.05, 0.3}, {0.95, 0.3}});
  EXPECT_EQ(marked(mask), block(0, 9, 3, 3));
}

TEST(OutsideCells, BarriersCloseAnOpeningForTheOutsideFill) {
  const OccupancyGrid f = unit_frame();
  cv::Mat walls;
  CellPainter p(f, walls);
  p.line({{4.5, 2.5}, {2.5, 2.5}, {2.5, 7.5}, {7.5, 7.5}, {7.5, 2.5}, {6.5, 2.5}});  // opening at column 5
  const int inside_row = 10 - 1 - 5;
  EXPECT_EQ(outside_cells(walls, cv::Mat()).at<uint8_t>(inside_row, 5), 255);  // leaks in
  cv::Mat barrier;
  CellPainter b(f, barrier);
  b.rect({5.0, 2.0, 6.0, 3.0});
  const cv::Mat outside = outside_cells(walls, barrier);
  EXPECT_EQ(outside.at<uint8_t>(inside_row, 5), 0);
  EXPECT_EQ(outside.at<uint8_t>(10 - 1 - 2, 5), 0);  // the opening itself is not outside
  EXPECT_EQ(outside.at<uint8_t>(0, 0), 255);
}

TEST(FillCavities, FillsTheSpaceBetweenTheLinesOfAWallButNotARoom) {
  const OccupancyGrid f(100, 60, 0.05, {0.0, 0.0});
  cv::Mat walls;
  CellPainter p(f, walls);
  p.line({{0.5, 0.5}, {4.5, 0.5}, {4.5, 2.5}, {0.5, 2.5}, {0.5, 0.5}});  // a 4 x 2 m room
  // A wall drawn as two lines 0.15 m apart (up-rows 30 and 33), closed at both ends (columns 20
  // and 60): up-rows 31, 32 of columns 21..59 are free between them.
  p.line({{1.0, 1.5}, {3.0, 1.5}, {3.0, 1.65}, {1.0, 1.65}, {1.0, 1.5}});
  const cv::Mat outside = outside_cells(walls, cv::Mat());
  const int before = cv::countNonZero(walls);
  const int filled = fill_cavities(walls, outside, 0.4, 0.05);
  EXPECT_EQ(filled, 39 * 2);
  EXPECT_EQ(cv::countNonZero(walls), before + filled);
  const Eigen::Vector2i room = f.world_to_cell({2.0, 0.9});
  EXPECT_EQ(walls.at<uint8_t>(room.y(), room.x()), 0);
}

TEST(FindDoorGap, FindsTheOpeningOfAHorizontalWallAsDeepAsTheWall) {
  // 0.1 m cells; a wall 0.2 m thick (up-rows 29, 30) along x with an opening at x 6.0..6.9, and
  // the outline of a door swinging up into the room above: x 6.0..6.9, y 3.0..3.9.
  const OccupancyGrid f(100, 60, 0.1, {0.0, 0.0});
  cv::Mat walls;
  CellPainter p(f, walls);
  p.rect({1.0, 2.9, 6.0, 3.1});
  p.rect({6.9, 2.9, 9.0, 3.1});
  const auto gap = find_door_gap(walls, f, {6.0, 3.0, 6.9, 3.9});
  ASSERT_TRUE(gap.has_value());
  EXPECT_NEAR(gap->x_min_m, 6.0, 1e-9);
  EXPECT_NEAR(gap->x_max_m, 6.9, 1e-9);
  EXPECT_NEAR(gap->y_min_m, 2.9, 1e-9);
  EXPECT_NEAR(gap->y_max_m, 3.1, 1e-9);
}

TEST(FindDoorGap, FindsAVerticalOpeningAndNothingWhereThereIsNone) {
  const OccupancyGrid f(60, 60, 0.1, {0.0, 0.0});
  cv::Mat walls;
  CellPainter p(f, walls);
  p.rect({4.0, 0.5, 4.1, 2.0});
  p.rect({4.0, 2.9, 4.1, 5.5});
  const auto gap = find_door_gap(walls, f, {3.15, 2.0, 4.05, 2.9});  // swing to the left
  ASSERT_TRUE(gap.has_value());
  EXPECT_NEAR(gap->x_min_m, 4.0, 1e-9);
  EXPECT_NEAR(gap->x_max_m, 4.1, 1e-9);
  EXPECT_NEAR(gap->y_min_m, 2.0, 1e-9);
  EXPECT_NEAR(gap->y_max_m, 2.9, 1e-9);
  EXPECT_FALSE(find_door_gap(walls, f, {1.0, 1.0, 1.9, 1.9}).has_value());  // in the middle of a room
}

}  // namespace
}  // namespace floorcue
