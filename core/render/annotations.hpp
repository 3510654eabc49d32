#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/render/canvas.hpp"

namespace floorcue {

// How a legend entry shows its colour.
enum class SwatchKind {
  kFill,         // a square filled with `fill` (blended over white, as it looks on the map)
  kFillOutline,  // the same with an opaque `outline`
  kLine,         // a horizontal line in `outline` (trajectories)
};

struct LegendEntry {
  std::string label;
  Rgba fill;
  Rgb outline;
  SwatchKind kind = SwatchKind::kFill;
};

struct LegendSection {
  std::string title;  // "" = no heading
  std::vector<LegendEntry> entries;
};

struct Legend {
  std::vector<LegendSection> sections;
  [[nodiscard]] bool empty() const;
};

struct LegendStyle {
  double font_scale = 0.45;
  int swatch_px = 14;  // side of a swatch square
  int row_px = 20;     // distance between entry rows
  int padding_px = 8;  // inside the box
  int gap_px = 6;      // swatch to label, and before a section heading
};

// Size of the legend box draw_legend paints (0 x 0 for an empty legend).
[[nodiscard]] cv::Size legend_size(const Legend& legend, const LegendStyle& style = {});
// Paints the legend in a white box with a grey border whose top-left pixel is `top_left`.
void draw_legend(Canvas& canvas, cv::Point top_left, const Legend& legend, const LegendStyle& style = {});

// A scale bar of a round length: 1, 2 or 5 times a power of ten metres.
struct ScaleBar {
  double length_m = 0.0;
  int length_px = 0;  // round(length_m * px_per_m)
  std::string label;  // e.g. "5 m", "0.5 m"
};

// The longest round length that is at most `max_length_px` long at `px_per_m` (at least
// 1 mm: tiny canvases get a bar longer than asked rather than none).
[[nodiscard]] ScaleBar choose_scale_bar(double px_per_m, int max_length_px);

struct ScaleBarStyle {
  int bar_height_px = 5;
  int tick_height_px = 5;  // above the bar, at both ends
  double font_scale = 0.45;
  int label_gap_px = 6;  // bar end to label
};

// Paints a solid black bar of exactly bar.length_px pixels, its first column at
// bottom_left.x and its bottom row at bottom_left.y, with end ticks above it and the label to
// its right. Returns the painted area.
cv::Rect draw_scale_bar(Canvas& canvas, cv::Point bottom_left, const ScaleBar& bar,
                        const ScaleBarStyle& style = {});
// Height of what draw_scale_bar paints.
[[nodiscard]] int scale_bar_height(const ScaleBar& bar, const ScaleBarStyle& style = {});

}  // namespace floorcue
