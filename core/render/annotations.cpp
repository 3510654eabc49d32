#include "core/render/annotations.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace floorcue {

namespace {

constexpr Rgba kBoxBorder{128, 128, 128, 255};
constexpr Rgb kWhite{255, 255, 255};

TextStyle label_style(const LegendStyle& s) {
  TextStyle t;
  t.font_scale = s.font_scale;
  t.v_align = VAlign::kMiddle;
  return t;
}

// Headings: a size larger (a thicker Hershey stroke smears at these sizes).
TextStyle heading_style(const LegendStyle& s) {
  TextStyle t = label_style(s);
  t.font_scale = s.font_scale * 1.15;
  return t;
}

void draw_swatch(Canvas& canvas, const cv::Rect& r, const LegendEntry& e) {
  switch (e.kind) {
    case SwatchKind::kFill:
      canvas.fill_rect_px(r, e.fill);
      canvas.outline_rect_px(r, {160, 160, 160, 255}, 1);
      break;
    case SwatchKind::kFillOutline:
      canvas.fill_rect_px(r, e.fill);
      canvas.outline_rect_px(r, with_alpha(e.outline), 2);
      break;
    case SwatchKind::kLine:
      canvas.fill_rect_px({r.x, r.y + r.height / 2 - 1, r.width, 3}, with_alpha(e.outline));
      break;
  }
}

}  // namespace

bool Legend::empty() const {
  return std::all_of(sections.begin(), sections.end(),
                     [](const LegendSection& s) { return s.title.empty() && s.entries.empty(); });
}

cv::Size legend_size(const Legend& legend, const LegendStyle& style) {
  if (legend.empty()) return {0, 0};
  int width = 0;
  int height = 0;
  bool first = true;
  for (const LegendSection& section : legend.sections) {
    if (section.title.empty() && section.entries.empty()) continue;
    if (!first) height += style.gap_px;
    first = false;
    if (!section.title.empty()) {
      width = std::max(width, Canvas::text_size(section.title, heading_style(style)).width);
      height += style.row_px;
    }
    for (const LegendEntry& e : section.entries) {
      width = std::max(width,
                       style.swatch_px + style.gap_px + Canvas::text_size(e.label, label_style(style)).width);
      height += style.row_px;
    }
  }
  return {width + 2 * style.padding_px, height + 2 * style.padding_px};
}

void draw_legend(Canvas& canvas, cv::Point top_left, const Legend& legend, const LegendStyle& style) {
  const cv::Size size = legend_size(legend, style);
  if (size.area() == 0) return;
  const cv::Rect box(top_left, size);
  canvas.fill_rect_px(box, with_alpha(kWhite));
  canvas.outline_rect_px(box, kBoxBorder, 1);
  const int x = top_left.x + style.padding_px;
  int y = top_left.y + style.padding_px;
  bool first = true;
  for (const LegendSection& section : legend.sections) {
    if (section.title.empty() && section.entries.empty()) continue;
    if (!first) y += style.gap_px;
    first = false;
    if (!section.title.empty()) {
      canvas.text_px({x, y + style.row_px / 2.0}, section.title, heading_style(style));
      y += style.row_px;
    }
    for (const LegendEntry& e : section.entries) {
      const cv::Rect swatch(x, y + (style.row_px - style.swatch_px) / 2, style.swatch_px, style.swatch_px);
      draw_swatch(canvas, swatch, e);
      canvas.text_px({x + style.swatch_px + style.gap_px, y + style.row_px / 2.0}, e.label,
                     label_style(style));
      y += style.row_px;
    }
  }
}

ScaleBar choose_scale_bar(double px_per_m, int max_length_px) {
  ScaleBar best;
  best.length_m = 0.001;
  if (std::isfinite(px_per_m) && px_per_m > 0.0) {
    for (int exponent = -3; exponent <= 6; ++exponent) {
      for (const double mantissa : {1.0, 2.0, 5.0}) {
        const double length_m = mantissa * std::pow(10.0, exponent);
        if (length_m * px_per_m <= max_length_px) best.length_m = length_m;
      }
    }
    best.length_px = static_cast<int>(std::lround(std::min(best.length_m * px_per_m, 1e9)));
  }
  std::ostringstream label;
  label << best.length_m << " m";
  best.label = label.str();
  return best;
}

int scale_bar_height(const ScaleBar& bar, const ScaleBarStyle& style) {
  TextStyle t;
  t.font_scale = style.font_scale;
  const int text_h = Canvas::text_size(bar.label, t).height;
  const int bar_h = style.bar_height_px + style.tick_height_px;
  // The label is centred on the bar; its descent may stick out below it (counted generously).
  return std::max(bar_h, style.tick_height_px + style.bar_height_px / 2 + text_h);
}

cv::Rect draw_scale_bar(Canvas& canvas, cv::Point bottom_left, const ScaleBar& bar,
                        const ScaleBarStyle& style) {
  constexpr Rgba kInk{0, 0, 0, 255};
  const int top = bottom_left.y - style.bar_height_px + 1;
  canvas.fill_rect_px({bottom_left.x, top, bar.length_px, style.bar_height_px}, kInk);
  const int tick_w = std::min(2, bar.length_px);
  canvas.fill_rect_px({bottom_left.x, top - style.tick_height_px, tick_w, style.tick_height_px}, kInk);
  canvas.fill_rect_px(
      {bottom_left.x + bar.length_px - tick_w, top - style.tick_height_px, tick_w, style.tick_height_px},
      kInk);
  TextStyle t;
  t.font_scale = style.font_scale;
  t.v_align = VAlign::kMiddle;
  const int label_x = bottom_left.x + bar.length_px + style.label_gap_px;
  canvas.text_px({label_x, top + style.bar_height_px / 2.0}, bar.label, t);
  const int width = bar.length_px + style.label_gap_px + Canvas::text_size(bar.label, t).width;
  const int height = scale_bar_height(bar, style);
  return {bottom_left.x, top - style.tick_height_px, width, height};
}

}  // namespace floorcue
