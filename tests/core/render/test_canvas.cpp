#include "core/render/canvas.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "core/common/error.hpp"

namespace floorcue {
namespace {

constexpr Rgb kWhitePixel{255, 255, 255};
constexpr Rgb kRed{255, 0, 0};

// 4 x 3 cells at 0.5 m/px with the origin (lower-left corner of the bottom-left cell) at (-1, 2):
// x spans [-1, 1), y spans [2, 3.5).
OccupancyGrid small_grid() { return OccupancyGrid(4, 3, 0.5, {-1.0, 2.0}, 0); }

TEST(Canvas, MapsWorldToPixelEdgesAtTheScale) {
  const Canvas canvas(small_grid(), 3, {5, 7, 2, 1});
  EXPECT_EQ(canvas.width_px(), 4 * 3 + 5 + 2);
  EXPECT_EQ(canvas.height_px(), 3 * 3 + 7 + 1);
  EXPECT_DOUBLE_EQ(canvas.px_per_m(), 6.0);
  // The top-left corner of the grid, (-1, 3.5), is the top-left corner of the map area.
  EXPECT_EQ(canvas.to_px({-1.0, 3.5}), Eigen::Vector2d(5.0, 7.0));
  // (0, 2) is the corner between columns 1 and 2 on the bottom edge: column 2, row 3.
  EXPECT_EQ(canvas.to_px({0.0, 2.0}), Eigen::Vector2d(5.0 + 2 * 3, 7.0 + 3 * 3));
  EXPECT_TRUE(canvas.to_world({11.0, 16.0}).isApprox(Point2(0.0, 2.0)));
  EXPECT_EQ(canvas.map_area_px(), cv::Rect(5, 7, 12, 9));
}

TEST(Canvas, DrawsEachCellAsAScaleBlockByState) {
  OccupancyGrid g = small_grid();
  g.set_value(1, 0, 100);  // occupied
  g.set_value(2, 2, -1);   // unknown
  g.set_value(3, 1, 30);   // free (a scale-mode value below 50)
  Canvas canvas(g, 2, {1, 1, 1, 1});
  canvas.draw_floor_plan(g);
  // Cell (u, v) covers pixels [1 + 2u, 3 + 2u) x [1 + 2v, 3 + 2v).
  for (int dy = 0; dy < 2; ++dy) {
    for (int dx = 0; dx < 2; ++dx) {
      EXPECT_EQ(canvas.pixel(3 + dx, 1 + dy), (Rgb{0, 0, 0}));
      EXPECT_EQ(canvas.pixel(5 + dx, 5 + dy), (Rgb{200, 200, 200}));
      EXPECT_EQ(canvas.pixel(7 + dx, 3 + dy), kWhitePixel);
    }
  }
  EXPECT_EQ(canvas.pixel(1, 1), kWhitePixel);
}

TEST(Canvas, FloorPlanWithoutFreeKeepsWhatIsUnderFreeCells) {
  OccupancyGrid g = small_grid();
  g.set_value(0, 0, 100);
  Canvas canvas(g, 1);
  canvas.fill_rect_px({0, 0, 4, 3}, with_alpha(kRed));
  canvas.draw_floor_plan(g, {.paint_free = false});
  EXPECT_EQ(canvas.pixel(0, 0), (Rgb{0, 0, 0}));
  EXPECT_EQ(canvas.pixel(1, 0), kRed);
}

TEST(Canvas, FloorPlanOfAnotherSizeIsAnError) {
  Canvas canvas(small_grid(), 1);
  EXPECT_THROW(canvas.draw_floor_plan(OccupancyGrid(5, 3, 0.5, {-1.0, 2.0})), Error);
}

TEST(Canvas, BlendUsesTheDocumentedIntegerFormula) {
  // (255 * 128 + 0 * 127 + 127) / 255 = 128; (0 * 128 + 255 * 127 + 127) / 255 = 127.
  EXPECT_EQ(blend_over({255, 0, 0, 128}, {0, 0, 255}), (Rgb{128, 0, 127}));
  EXPECT_EQ(blend_over({10, 20, 30, 255}, {200, 200, 200}), (Rgb{10, 20, 30}));
  EXPECT_EQ(blend_over({10, 20, 30, 0}, {200, 201, 202}), (Rgb{200, 201, 202}));
  EXPECT_EQ(alpha_from_opacity(0.3), 77);  // 76.5 rounds up
  EXPECT_EQ(alpha_from_opacity(2.0), 255);
  EXPECT_EQ(alpha_from_opacity(-1.0), 0);
  EXPECT_EQ(alpha_from_opacity(std::numeric_limits<double>::quiet_NaN()), 0);
}

TEST(Canvas, FillRectCoversThePixelsWhoseCentresItContains) {
  // Scale 1 at 1 m/px from origin (0, 0): world x = pixel x, world y = 10 - pixel y.
  Canvas canvas(OccupancyGrid(10, 10, 1.0, {0.0, 0.0}), 1);
  canvas.fill_rect({1.4, 4.0, 3.6, 6.49}, with_alpha(kRed));  // x: centres 1.5, 2.5, 3.5
  for (int x = 0; x < 6; ++x) {
    EXPECT_EQ(canvas.pixel(x, 5), (x >= 1 && x <= 3) ? kRed : kWhitePixel) << "x = " << x;
  }
  // y from 4.0 to 6.49: pixel rows 4 (centre y 5.5) and 5 (4.5); row 3 (centre 6.5) is out.
  EXPECT_EQ(canvas.pixel(2, 3), kWhitePixel);
  EXPECT_EQ(canvas.pixel(2, 4), kRed);
  EXPECT_EQ(canvas.pixel(2, 6), kWhitePixel);
}

TEST(Canvas, InvertedRectIsDrawnNormalized) {
  Canvas canvas(OccupancyGrid(10, 10, 1.0, {0.0, 0.0}), 1);
  canvas.fill_rect({3.0, 6.0, 1.0, 4.0}, with_alpha(kRed));
  EXPECT_EQ(canvas.pixel(2, 5), kRed);
}

TEST(Canvas, OutlineRectIsACrispBandInsideTheRect) {
  Canvas canvas(OccupancyGrid(10, 10, 1.0, {0.0, 0.0}), 2);
  canvas.outline_rect({1.0, 1.0, 4.0, 4.0}, with_alpha(kRed), 1);
  // x from 1 to 4 m -> pixels 2..7; y from 4 m (row 6 -> pixel 12) down to 1 m (pixel 18): 12..17.
  EXPECT_EQ(canvas.pixel(4, 12), kRed);         // top band
  EXPECT_EQ(canvas.pixel(4, 17), kRed);         // bottom band
  EXPECT_EQ(canvas.pixel(2, 14), kRed);         // left band
  EXPECT_EQ(canvas.pixel(7, 14), kRed);         // right band
  EXPECT_EQ(canvas.pixel(4, 14), kWhitePixel);  // inside
  EXPECT_EQ(canvas.pixel(3, 13), kWhitePixel);  // one pixel wide
  EXPECT_EQ(canvas.pixel(1, 14), kWhitePixel);  // outside
  EXPECT_EQ(canvas.pixel(8, 14), kWhitePixel);
  EXPECT_EQ(canvas.pixel(4, 11), kWhitePixel);
  EXPECT_EQ(canvas.pixel(4, 18), kWhitePixel);
}

// Property: fill_polygon paints exactly the pixels whose centres geometry.hpp's contains() puts
// inside the polygon (random polygons; a centre exactly on an edge has probability zero).
TEST(Canvas, FillPolygonAgreesWithContainsAtPixelCentres) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> coord(-1.0, 11.0);
  for (int trial = 0; trial < 20; ++trial) {
    Polygon poly;
    for (int i = 0; i < 3 + trial % 5; ++i) poly.push_back({coord(rng), coord(rng)});
    Canvas canvas(OccupancyGrid(10, 10, 1.0, {0.0, 0.0}), 2);
    canvas.fill_polygon(poly, with_alpha(kRed));
    for (int y = 0; y < canvas.height_px(); ++y) {
      for (int x = 0; x < canvas.width_px(); ++x) {
        const bool inside = contains(poly, canvas.to_world({x + 0.5, y + 0.5}));
        ASSERT_EQ(canvas.pixel(x, y) == kRed, inside) << "trial " << trial << " pixel " << x << "," << y;
      }
    }
  }
}

TEST(Canvas, TranslucentFillBlendsOverWhatIsThere) {
  Canvas canvas(OccupancyGrid(4, 4, 1.0, {0.0, 0.0}), 1);
  canvas.fill_polygon({{0.0, 0.0}, {4.0, 0.0}, {4.0, 4.0}, {0.0, 4.0}}, {255, 0, 0, 128});
  EXPECT_EQ(canvas.pixel(1, 1), (Rgb{255, 127, 127}));  // (0 * 128 + 255 * 127 + 127) / 255 = 127
}

TEST(Canvas, OverlayCellsBlendsEachCellOverItsBlock) {
  Canvas canvas(small_grid(), 2);
  cv::Mat cells(3, 4, CV_8UC4, cv::Scalar(0, 0, 0, 0));
  cells.at<cv::Vec4b>(1, 2) = {0, 0, 255, 255};  // RGBA: opaque blue
  canvas.overlay_cells(cells);
  EXPECT_EQ(canvas.pixel(5, 3), (Rgb{0, 0, 255}));
  EXPECT_EQ(canvas.pixel(3, 3), kWhitePixel);
  EXPECT_THROW(canvas.overlay_cells(cv::Mat(3, 4, CV_8UC3)), Error);
}

TEST(Canvas, LinesAndArrowsPaintAlongTheirPath) {
  Canvas canvas(OccupancyGrid(20, 20, 1.0, {0.0, 0.0}), 1);
  canvas.arrow({2.0, 10.5}, {18.0, 10.5}, with_alpha(kRed), 1, 6);
  // On the shaft (y = 10.5 is pixel row 9's centre): antialiased, so nearly full red.
  const Rgb shaft = canvas.pixel(8, 9);
  EXPECT_EQ(shaft.r, 255);
  EXPECT_LT(shaft.g, 40);
  EXPECT_EQ(canvas.pixel(8, 7), kWhitePixel);
  EXPECT_EQ(canvas.pixel(8, 3), kWhitePixel);
  // The head spans x 12..18 with a half-width of 0.45 * 6 = 2.7 px at its base: at x = 13.5 it
  // is 2.25 px wide each side, so row 8 (1 px off the axis) is inside, row 5 is not.
  const Rgb head = canvas.pixel(13, 8);
  EXPECT_GT(head.r, 200);
  EXPECT_LT(head.g, 128);
  EXPECT_EQ(canvas.pixel(13, 5), kWhitePixel);
}

TEST(Canvas, NonFiniteOrHugeCoordinatesDrawNothingAndDoNotCrash) {
  Canvas canvas(OccupancyGrid(10, 10, 1.0, {0.0, 0.0}), 1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  canvas.fill_rect({nan, 0.0, 5.0, 5.0}, with_alpha(kRed));
  canvas.fill_polygon({{0.0, 0.0}, {inf, 0.0}, {5.0, 5.0}}, with_alpha(kRed));
  canvas.line({0.0, 0.0}, {nan, 1.0}, with_alpha(kRed));
  canvas.circle({nan, 1.0}, 3.0, with_alpha(kRed));
  canvas.text({inf, 1.0}, "x", {});
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x) ASSERT_EQ(canvas.pixel(x, y), kWhitePixel);
  canvas.fill_rect({-1e300, -1e300, 1e300, 1e300}, with_alpha(kRed));  // clamped: fills all
  EXPECT_EQ(canvas.pixel(5, 5), kRed);
  canvas.line({-1e300, 5.0}, {1e300, 5.0}, with_alpha(kWhitePixel), 3);
}

TEST(Canvas, TextStaysInsideItsMeasuredBox) {
  Canvas canvas(OccupancyGrid(100, 40, 1.0, {0.0, 0.0}), 1);
  const TextStyle style{.font_scale = 0.5};
  const cv::Size size = Canvas::text_size("Hg", style);
  canvas.text_px({10.0, 10.0}, "Hg", style);
  int dark_inside = 0;
  for (int y = 0; y < canvas.height_px(); ++y) {
    for (int x = 0; x < canvas.width_px(); ++x) {
      const bool dark = canvas.pixel(x, y).r < 128;
      const bool in_box = x >= 8 && x < 12 + size.width && y >= 8 && y < 12 + size.height;
      if (dark && !in_box) FAIL() << "ink outside the measured box at " << x << "," << y;
      dark_inside += dark ? 1 : 0;
    }
  }
  EXPECT_GT(dark_inside, 10);
}

TEST(Canvas, HersheyTextReplacesWhatTheFontCannotDraw) {
  EXPECT_EQ(hershey_text("K\xc3\xbc"
                         "che 3"),
            "K?che 3");
  EXPECT_EQ(hershey_text("tab\there"), "tab?here");
  EXPECT_EQ(hershey_text("plain"), "plain");
}

TEST(Canvas, RefusesAbsurdSizes) {
  EXPECT_THROW(Canvas(small_grid(), 0), Error);
  EXPECT_THROW(Canvas(OccupancyGrid(1000, 1000, 0.05, {0.0, 0.0}), 16), Error);  // 256 Mpx
  EXPECT_THROW(Canvas(OccupancyGrid(), 1), Error);
  EXPECT_THROW((void)Canvas(small_grid(), 1).pixel(4, 0), Error);
}

}  // namespace
}  // namespace floorcue
