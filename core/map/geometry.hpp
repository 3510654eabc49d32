#pragma once

#include <vector>

#include <Eigen/Core>

namespace floorcue {

using Point2 = Eigen::Vector2d;       // map-frame metres
using Polygon = std::vector<Point2>;  // simple polygon, implicit closing edge, any orientation

// Axis-aligned rectangle in map-frame metres. Valid when min < max on both axes.
struct Rect {
  double x_min_m = 0.0;
  double y_min_m = 0.0;
  double x_max_m = 0.0;
  double y_max_m = 0.0;

  [[nodiscard]] double width_m() const { return x_max_m - x_min_m; }
  [[nodiscard]] double height_m() const { return y_max_m - y_min_m; }
  [[nodiscard]] bool valid() const { return x_min_m < x_max_m && y_min_m < y_max_m; }
  [[nodiscard]] Point2 center() const { return {(x_min_m + x_max_m) / 2, (y_min_m + y_max_m) / 2}; }
  // The same rectangle with min/max swapped where they were inverted.
  [[nodiscard]] Rect normalized() const;
  [[nodiscard]] bool contains(const Point2& p) const {
    return p.x() >= x_min_m && p.x() <= x_max_m && p.y() >= y_min_m && p.y() <= y_max_m;
  }
  [[nodiscard]] bool intersects(const Rect& o) const {
    return x_min_m < o.x_max_m && o.x_min_m < x_max_m && y_min_m < o.y_max_m && o.y_min_m < y_max_m;
  }
  friend bool operator==(const Rect&, const Rect&) = default;
};

// Signed area (positive when counter-clockwise).
[[nodiscard]] double signed_area(const Polygon& polygon);
// Even-odd point-in-polygon test; points exactly on an edge may go either way.
[[nodiscard]] bool contains(const Polygon& polygon, const Point2& p);
// Bounding box of a polygon (an invalid Rect when the polygon is empty).
[[nodiscard]] Rect bounding_box(const Polygon& polygon);

}  // namespace floorcue
