#include "core/map/geometry.hpp"

#include <algorithm>
#include <limits>

namespace floorcue {

Rect Rect::normalized() const {
  return {std::min(x_min_m, x_max_m), std::min(y_min_m, y_max_m), std::max(x_min_m, x_max_m),
          std::max(y_min_m, y_max_m)};
}

double signed_area(const Polygon& polygon) {
  double twice = 0.0;
  for (size_t i = 0, n = polygon.size(); i < n; ++i) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[(i + 1) % n];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return twice / 2.0;
}

bool contains(const Polygon& polygon, const Point2& p) {
  bool inside = false;
  for (size_t i = 0, n = polygon.size(), j = n - 1; i < n; j = i++) {
    const Point2& a = polygon[i];
    const Point2& b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      inside = !inside;
    }
  }
  return inside;
}

Rect bounding_box(const Polygon& polygon) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Rect r{kInf, kInf, -kInf, -kInf};
  for (const Point2& p : polygon) {
    r.x_min_m = std::min(r.x_min_m, p.x());
    r.y_min_m = std::min(r.y_min_m, p.y());
    r.x_max_m = std::max(r.x_max_m, p.x());
    r.y_max_m = std::max(r.y_max_m, p.y());
  }
  return r;
}

}  // namespace floorcue
