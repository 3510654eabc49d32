#include "core/render/annotations.hpp"

#include <gtest/gtest.h>

namespace floorcue {
namespace {

constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kBlack{0, 0, 0};

Canvas blank(int w, int h) { return Canvas(OccupancyGrid(w, h, 1.0, {0.0, 0.0}), 1); }

TEST(ChooseScaleBar, PicksTheLongestRoundLengthThatFits) {
  // 40 px/m (0.05 m/px at scale 2): 5 m = 200 px fits in 200 (inclusive), 10 m does not.
  ScaleBar b = choose_scale_bar(40.0, 200);
  EXPECT_DOUBLE_EQ(b.length_m, 5.0);
  EXPECT_EQ(b.length_px, 200);
  EXPECT_EQ(b.label, "5 m");
  b = choose_scale_bar(40.0, 130);  // 2 m = 80 px; 5 m = 200 px is too long
  EXPECT_DOUBLE_EQ(b.length_m, 2.0);
  EXPECT_EQ(b.length_px, 80);
  b = choose_scale_bar(100.0, 60);  // 0.5 m = 50 px
  EXPECT_EQ(b.label, "0.5 m");
  EXPECT_EQ(b.length_px, 50);
  b = choose_scale_bar(0.7, 100);  // 100 m = 70 px
  EXPECT_EQ(b.label, "100 m");
  EXPECT_EQ(b.length_px, 70);
}

TEST(ChooseScaleBar, DegenerateInputStillGivesABar) {
  EXPECT_DOUBLE_EQ(choose_scale_bar(40.0, 0).length_m, 0.001);
  EXPECT_EQ(choose_scale_bar(0.0, 100).length_px, 0);
}

TEST(DrawScaleBar, BarIsExactlyItsLengthInPixels) {
  Canvas canvas = blank(120, 40);
  const ScaleBar bar{2.0, 37, "2 m"};
  const cv::Rect painted = draw_scale_bar(canvas, {10, 30}, bar);
  // Bar rows 26..30 (5 px high, bottom row 30), columns 10..46; the label starts 6 px later.
  for (int x = 5; x < 52; ++x) {
    EXPECT_EQ(canvas.pixel(x, 28), (x >= 10 && x < 47) ? kBlack : kWhite) << "x = " << x;
  }
  EXPECT_EQ(canvas.pixel(10, 25), kBlack);  // end ticks above the bar
  EXPECT_EQ(canvas.pixel(46, 25), kBlack);
  EXPECT_EQ(canvas.pixel(28, 25), kWhite);
  EXPECT_EQ(canvas.pixel(28, 31), kWhite);
  EXPECT_EQ(painted.x, 10);
  EXPECT_GT(painted.width, 37);
}

TEST(Legend, EmptyLegendHasNoSizeAndPaintsNothing) {
  Canvas canvas = blank(20, 20);
  const Legend legend{{{"", {}}}};
  EXPECT_TRUE(legend.empty());
  EXPECT_EQ(legend_size(legend), cv::Size(0, 0));
  draw_legend(canvas, {0, 0}, legend);
  EXPECT_EQ(canvas.pixel(0, 0), kWhite);
}

TEST(Legend, PaintsSwatchesInRowsInsideABorderedBox) {
  const LegendStyle style;  // padding 8, row 20, swatch 14
  const Legend legend{{{"",
                        {{"red", {255, 0, 0, 255}, {0, 0, 0}, SwatchKind::kFill},
                         {"blue", {0, 0, 255, 255}, {0, 255, 0}, SwatchKind::kFillOutline}}}}};
  const cv::Size size = legend_size(legend, style);
  EXPECT_EQ(size.height, 2 * 20 + 2 * 8);
  Canvas canvas = blank(200, 100);
  draw_legend(canvas, {5, 5}, legend, style);
  // Row k's swatch: x from 5 + 8 = 13, y from 5 + 8 + 20 k + (20 - 14) / 2 = 16 + 20 k, 14 px.
  EXPECT_EQ(canvas.pixel(20, 23), (Rgb{255, 0, 0}));
  EXPECT_EQ(canvas.pixel(20, 43), (Rgb{0, 0, 255}));
  EXPECT_EQ(canvas.pixel(13, 43), (Rgb{0, 255, 0}));     // opaque outline of the second
  EXPECT_EQ(canvas.pixel(5, 5), (Rgb{128, 128, 128}));   // border
  EXPECT_EQ(canvas.pixel(5 + size.width, 5), kWhite);  // just outside
  const Legend with_heading{{{"Rooms", legend.sections[0].entries}}};
  EXPECT_EQ(legend_size(with_heading, style).height, size.height + 20);
}

}  // namespace
}  // namespace floorcue
