#pragma once

#include <QPainter>
#include <QRect>

namespace floorcue::editor {

// The largest 1, 2 or 5 x 10^k metres not longer than `max_m` (max_m > 0).
[[nodiscard]] double nice_scale_length_m(double max_m);
// "50 cm", "1 m", "20 m".
[[nodiscard]] QString scale_label(double length_m);
// A scale bar in the bottom-left corner of `viewport_px`, at most ~120 px long.
void draw_scale_bar(QPainter& painter, const QRect& viewport_px, double pixels_per_metre);

}  // namespace floorcue::editor
