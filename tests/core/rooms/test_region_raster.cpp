#include "core/map/region_raster.hpp"

#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/common/error.hpp"

namespace floorcue {
namespace {

// Builds a CV_32S label image from rows of digits (row 0 = top image row).
cv::Mat labels_from(const std::vector<std::string>& rows) {
  cv::Mat m(static_cast<int>(rows.size()), static_cast<int>(rows[0].size()), CV_32S, cv::Scalar(0));
  for (int r = 0; r < m.rows; ++r) {
    for (int c = 0; c < m.cols; ++c) m.at<int>(r, c) = rows[r][c] - '0';
  }
  return m;
}

bool same(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(a != b) == 0;
}

cv::Mat round_trip(const cv::Mat& labels, const OccupancyGrid& grid) {
  std::vector<std::pair<int, Polygon>> polygons;
  for (const LabelPolygon& lp : polygons_from_labels(labels, grid))
    polygons.emplace_back(lp.label, lp.polygon);
  return rasterize_polygons(polygons, grid);
}

void expect_polygon(const Polygon& actual, const Polygon& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (size_t i = 0; i < actual.size(); ++i) {
    EXPECT_NEAR(actual[i].x(), expected[i].x(), 1e-9) << "vertex " << i;
    EXPECT_NEAR(actual[i].y(), expected[i].y(), 1e-9) << "vertex " << i;
  }
}

TEST(PolygonsFromLabels, LShapeIsTracedCounterClockwiseFromItsTopLeftCorner) {
  const OccupancyGrid grid(2, 3, 1.0, {0.0, 0.0});
  const auto result = polygons_from_labels(labels_from({"10", "10", "11"}), grid);
  ASSERT_EQ(result.size(), 1u);
  // Pixel (0, 0) spans x [0, 1], y [2, 3]; the outline runs down the left side first.
  expect_polygon(result[0].polygon, {{0, 3}, {0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 3}});
  EXPECT_DOUBLE_EQ(signed_area(result[0].polygon), 4.0);
  EXPECT_EQ(result[0].pixel_count, 4);
  EXPECT_EQ(result[0].piece_count, 1);
  EXPECT_EQ(result[0].hole_count, 0);
  EXPECT_EQ(result[0].dropped_pixels, 0);
}

TEST(PolygonsFromLabels, OnePixelRoomAtAnOffsetOriginIsItsPixelSquare) {
  // JMap's origin; pixel (1, 1) of a 3 x 3 grid spans x [ox + 0.05, ox + 0.10], y the same.
  const Point2 o{-13.9155, -24.59537};
  const OccupancyGrid grid(3, 3, 0.05, o);
  const auto result = polygons_from_labels(labels_from({"000", "050", "000"}), grid);
  ASSERT_EQ(result.size(), 1u);
  EXPECT_EQ(result[0].label, 5);
  const Point2 a = o + Point2(0.05, 0.05);
  const Point2 b = o + Point2(0.10, 0.10);
  expect_polygon(result[0].polygon, {{a.x(), b.y()}, {a.x(), a.y()}, {b.x(), a.y()}, {b.x(), b.y()}});
  EXPECT_TRUE(same(round_trip(labels_from({"000", "050", "000"}), grid), labels_from({"000", "050", "000"})));
}

TEST(PolygonsFromLabels, KeepsTheLargestPieceAndCountsTheRest) {
  const OccupancyGrid grid(5, 3, 0.5, {1.0, -2.0});
  // Label 1: a 2 x 2 square and one pixel that touches it only at a corner (not 4-connected).
  const auto result = polygons_from_labels(labels_from({"11000", "11000", "00122"}), grid);
  ASSERT_EQ(result.size(), 2u);
  EXPECT_EQ(result[0].label, 1);
  EXPECT_EQ(result[0].piece_count, 2);
  EXPECT_EQ(result[0].pixel_count, 5);
  EXPECT_EQ(result[0].dropped_pixels, 1);
  EXPECT_EQ(result[0].polygon.size(), 4u);
  EXPECT_DOUBLE_EQ(signed_area(result[0].polygon), 4 * 0.25);
  EXPECT_EQ(result[1].label, 2);
  EXPECT_EQ(result[1].piece_count, 1);
}

TEST(PolygonsFromLabels, HoleIsCountedAndCoveredByTheOutline) {
  const OccupancyGrid grid(5, 5, 1.0, {0.0, 0.0});
  const cv::Mat labels = labels_from({"00000", "01110", "01210", "01110", "00000"});
  const auto result = polygons_from_labels(labels, grid);
  ASSERT_EQ(result.size(), 2u);
  EXPECT_EQ(result[0].hole_count, 1);
  EXPECT_EQ(result[0].hole_pixels, 1);
  expect_polygon(result[0].polygon, {{1, 4}, {1, 1}, {4, 1}, {4, 4}});
  // Painting label 2 after label 1 restores the image exactly.
  EXPECT_TRUE(same(round_trip(labels, grid), labels));
}

TEST(PolygonsFromLabels, GapThatTouchesTheOutsideAtACornerIsNotAHole) {
  // The 0 in the middle reaches the outside through the corner at lattice point (2, 2): the
  // outline passes that point twice and still rasterizes back exactly.
  const OccupancyGrid grid(3, 3, 0.1, {-0.3, 0.7});
  const cv::Mat labels = labels_from({"111", "101", "110"});
  const auto result = polygons_from_labels(labels, grid);
  ASSERT_EQ(result.size(), 1u);
  EXPECT_EQ(result[0].piece_count, 1);
  EXPECT_EQ(result[0].hole_count, 0);
  EXPECT_NEAR(signed_area(result[0].polygon), 7 * 0.01, 1e-12);
  EXPECT_TRUE(same(round_trip(labels, grid), labels));
}

TEST(PolygonsFromLabels, SimplificationCutsAStaircaseToATriangle) {
  const OccupancyGrid grid(6, 6, 0.1, {0.0, 0.0});
  // A staircase triangle: row r holds r + 1 pixels.
  const cv::Mat labels = labels_from({"100000", "110000", "111000", "111100", "111110", "111111"});
  const auto exact = polygons_from_labels(labels, grid);
  const auto simple = polygons_from_labels(labels, grid, 0.08);
  EXPECT_EQ(exact[0].polygon.size(), 14u);  // 3 corners + 11 stair steps
  EXPECT_EQ(simple[0].polygon.size(), 3u);
  EXPECT_GT(signed_area(simple[0].polygon), 0.0);
  // The area changes by less than half a pixel per step.
  EXPECT_NEAR(signed_area(simple[0].polygon), signed_area(exact[0].polygon), 6 * 0.5 * 0.01);
}

TEST(PolygonsFromLabels, RejectsAWrongTypeOrSize) {
  const OccupancyGrid grid(3, 2, 0.05, {0.0, 0.0});
  EXPECT_THROW((void)polygons_from_labels(cv::Mat(2, 3, CV_8U, cv::Scalar(1)), grid), Error);
  EXPECT_THROW((void)polygons_from_labels(cv::Mat(3, 3, CV_32S, cv::Scalar(1)), grid), Error);
}

// A random 4-connected blob of `label` grown into empty pixels, with its holes filled.
// Returns false (leaving `labels` unchanged) when filling would swallow another label.
bool grow_blob(cv::Mat& labels, int label, int pixels, std::mt19937& rng) {
  std::uniform_int_distribution<int> col_of(0, labels.cols - 1);
  std::uniform_int_distribution<int> row_of(0, labels.rows - 1);
  cv::Point seed(col_of(rng), row_of(rng));
  if (labels.at<int>(seed) != 0) return false;
  cv::Mat blob(labels.size(), CV_8U, cv::Scalar(0));
  std::vector<cv::Point> cells{seed};
  blob.at<uchar>(seed) = 1;
  const cv::Point steps[] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  for (int tries = 0; tries < 50 * pixels && static_cast<int>(cells.size()) < pixels; ++tries) {
    const cv::Point p = cells[std::uniform_int_distribution<size_t>(0, cells.size() - 1)(rng)] +
                        steps[std::uniform_int_distribution<int>(0, 3)(rng)];
    if (!cv::Rect(0, 0, labels.cols, labels.rows).contains(p) || blob.at<uchar>(p) || labels.at<int>(p))
      continue;
    blob.at<uchar>(p) = 1;
    cells.push_back(p);
  }
  // Holes: 8-connected areas outside the blob that do not reach the image frame.
  cv::Mat padded;
  cv::copyMakeBorder(blob == 0, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(255));
  cv::Mat comp;
  cv::connectedComponents(padded, comp, 8, CV_32S);
  const cv::Mat filled = (comp(cv::Rect(1, 1, labels.cols, labels.rows)) != comp.at<int>(0, 0));
  if (cv::countNonZero((labels != 0) & filled) > 0) return false;
  labels.setTo(label, filled);
  return true;
}

TEST(PolygonsFromLabels, RandomHoleFreeBlobsRoundTripExactly) {
  std::mt19937 rng(20240531);
  for (int trial = 0; trial < 300; ++trial) {
    const int w = std::uniform_int_distribution<int>(1, 24)(rng);
    const int h = std::uniform_int_distribution<int>(1, 24)(rng);
    const Point2 origin{std::uniform_real_distribution<double>(-50, 50)(rng),
                        std::uniform_real_distribution<double>(-50, 50)(rng)};
    const OccupancyGrid grid(w, h, 0.05, origin);
    cv::Mat labels(h, w, CV_32S, cv::Scalar(0));
    for (int label = 1; label <= 4; ++label) {
      (void)grow_blob(labels, label, std::uniform_int_distribution<int>(1, w * h / 2 + 1)(rng), rng);
    }
    const auto polygons = polygons_from_labels(labels, grid);
    for (const LabelPolygon& lp : polygons) {
      ASSERT_EQ(lp.piece_count, 1) << "trial " << trial;
      ASSERT_EQ(lp.hole_count, 0) << "trial " << trial;
      EXPECT_NEAR(signed_area(lp.polygon), lp.pixel_count * 0.05 * 0.05, 1e-9) << "trial " << trial;
    }
    ASSERT_TRUE(same(round_trip(labels, grid), labels))
        << "trial " << trial << " (" << w << " x " << h << ")";
  }
}

TEST(PolygonsFromLabels, OutlinesHaveNoCollinearVertices) {
  std::mt19937 rng(7);
  const OccupancyGrid grid(20, 20, 1.0, {0.0, 0.0});
  cv::Mat labels(20, 20, CV_32S, cv::Scalar(0));
  for (int label = 1; label <= 5; ++label) (void)grow_blob(labels, label, 60, rng);
  for (const LabelPolygon& lp : polygons_from_labels(labels, grid)) {
    const size_t n = lp.polygon.size();
    for (size_t i = 0; i < n; ++i) {
      const Point2 in = lp.polygon[i] - lp.polygon[(i + n - 1) % n];
      const Point2 out = lp.polygon[(i + 1) % n] - lp.polygon[i];
      EXPECT_NE(in.x() * out.y() - in.y() * out.x(), 0.0) << "label " << lp.label << " vertex " << i;
    }
  }
}

TEST(RasterizePolygons, PaintsExactlyThePixelsWhoseCentreIsInside) {
  std::mt19937 rng(99);
  const OccupancyGrid grid(40, 30, 0.1, {-1.234, 5.678});
  for (int trial = 0; trial < 50; ++trial) {
    // A random star-shaped polygon around a random centre, partly outside the grid.
    const Point2 c = grid.bounds().center() + Point2(std::normal_distribution<double>(0, 1)(rng),
                                                     std::normal_distribution<double>(0, 1)(rng));
    Polygon poly;
    const int n = std::uniform_int_distribution<int>(3, 12)(rng);
    for (int k = 0; k < n; ++k) {
      const double a = 2 * M_PI * k / n;
      const double r = std::uniform_real_distribution<double>(0.2, 2.5)(rng);
      poly.push_back(c + r * Point2(std::cos(a), std::sin(a)));
    }
    const cv::Mat raster = rasterize_polygons({{3, poly}}, grid);
    for (int row = 0; row < grid.height_px(); ++row) {
      for (int col = 0; col < grid.width_px(); ++col) {
        ASSERT_EQ(raster.at<int>(row, col), contains(poly, grid.cell_center(col, row)) ? 3 : 0)
            << "trial " << trial << " pixel " << col << "," << row;
      }
    }
  }
}

TEST(RasterizePolygons, LaterPolygonsWinAndDegenerateOnesPaintNothing) {
  const OccupancyGrid grid(4, 1, 1.0, {0.0, 0.0});
  const Polygon left{{0, 0}, {3, 0}, {3, 1}, {0, 1}};
  const Polygon right{{2, 0}, {4, 0}, {4, 1}, {2, 1}};
  const cv::Mat raster = rasterize_polygons({{1, left}, {2, right}, {9, {{0, 0}, {4, 1}}}}, grid);
  EXPECT_TRUE(same(raster, labels_from({"1122"})));
}

TEST(RasterizeRooms, LabelsAreIndexPlusOneOrRoomId) {
  Level level;
  level.floor_plan.grid = OccupancyGrid(3, 1, 1.0, {0.0, 0.0});
  level.rooms.push_back(Room{7, "", "", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}});
  level.rooms.push_back(Room{3, "", "", {}});  // no region yet
  level.rooms.push_back(Room{4, "", "", {{2, 0}, {3, 0}, {3, 1}, {2, 1}}});
  EXPECT_TRUE(same(rasterize_rooms(level), labels_from({"103"})));
  EXPECT_TRUE(same(rasterize_rooms(level, RoomLabelValue::kRoomId), labels_from({"704"})));
  EXPECT_TRUE(rasterize_rooms(Level{}).empty());
}

}  // namespace
}  // namespace floorcue
