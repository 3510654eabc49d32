#include "editor/view/scale_bar.hpp"

#include <cmath>

namespace floorcue::editor {

namespace {
constexpr double kMaxBarPx = 120;
constexpr int kMarginPx = 12;
}  // namespace

double nice_scale_length_m(double max_m) {
  const double decade = std::pow(10.0, std::floor(std::log10(max_m)));
  for (const double step : {5.0, 2.0, 1.0}) {
    if (step * decade <= max_m * (1 + 1e-9)) return step * decade;
  }
  return decade;
}

QString scale_label(double length_m) {
  if (length_m < 1) return QStringLiteral("%1 cm").arg(std::round(length_m * 1000) / 10);
  if (length_m >= 1000) return QStringLiteral("%1 km").arg(length_m / 1000);
  return QStringLiteral("%1 m").arg(length_m);
}

void draw_scale_bar(QPainter& painter, const QRect& viewport_px, double pixels_per_metre) {
  if (pixels_per_metre <= 0) return;
  const double length_m = nice_scale_length_m(kMaxBarPx / pixels_per_metre);
  const int length_px = static_cast<int>(std::lround(length_m * pixels_per_metre));
  const QString label = scale_label(length_m);
  const QFontMetrics metrics(painter.font());
  const int x0 = viewport_px.left() + kMarginPx;
  const int y0 = viewport_px.bottom() - kMarginPx;
  const QRect box(x0 - 6, y0 - metrics.height() - 12,
                  std::max(length_px, metrics.horizontalAdvance(label)) + 12, metrics.height() + 18);
  painter.setRenderHint(QPainter::Antialiasing, false);
  painter.setPen(Qt::NoPen);
  painter.setBrush(QColor(255, 255, 255, 210));
  painter.drawRect(box);
  painter.setPen(QPen(Qt::black, 2));
  painter.drawLine(x0, y0, x0 + length_px, y0);
  painter.drawLine(x0, y0 - 5, x0, y0 + 1);
  painter.drawLine(x0 + length_px, y0 - 5, x0 + length_px, y0 + 1);
  painter.drawText(QPoint(x0, y0 - 8), label);
}

}  // namespace floorcue::editor
