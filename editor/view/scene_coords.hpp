#pragma once

#include <QPointF>
#include <QRectF>

#include "core/map/geometry.hpp"

namespace floorcue::editor {

// The scene is the map frame in metres with y flipped: Qt's y grows downwards, the map's
// upwards (map_server convention). These are the only places that know it.
[[nodiscard]] inline QPointF to_scene(const Point2& p) { return {p.x(), -p.y()}; }
[[nodiscard]] inline Point2 to_world(const QPointF& s) { return {s.x(), -s.y()}; }
// The scene rectangle covering `r` (an inverted rectangle is shown normalized).
[[nodiscard]] inline QRectF to_scene(const Rect& r) {
  const Rect n = r.normalized();
  return QRectF(QPointF(n.x_min_m, -n.y_max_m), QPointF(n.x_max_m, -n.y_min_m));
}
[[nodiscard]] inline Rect to_world(const QRectF& s) {
  const QRectF n = s.normalized();
  return {n.left(), -n.bottom(), n.right(), -n.top()};
}

}  // namespace floorcue::editor
