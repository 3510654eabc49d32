#include "editor/tools/resize_handles.hpp"

namespace floorcue::editor {

std::array<Point2, kHandleCount> handle_points(const Rect& rect) {
  const Rect r = rect.normalized();
  const double cx = (r.x_min_m + r.x_max_m) / 2;
  const double cy = (r.y_min_m + r.y_max_m) / 2;
  return {Point2{r.x_min_m, r.y_max_m}, Point2{cx, r.y_max_m},        Point2{r.x_max_m, r.y_max_m},
          Point2{r.x_max_m, cy},        Point2{r.x_max_m, r.y_min_m}, Point2{cx, r.y_min_m},
          Point2{r.x_min_m, r.y_min_m}, Point2{r.x_min_m, cy}};
}

Rect resize_rect(const Rect& rect, Handle handle, const Point2& to) {
  Rect r = rect.normalized();
  const bool left = handle == Handle::kTopLeft || handle == Handle::kLeft || handle == Handle::kBottomLeft;
  const bool right =
      handle == Handle::kTopRight || handle == Handle::kRight || handle == Handle::kBottomRight;
  const bool top = handle == Handle::kTopLeft || handle == Handle::kTop || handle == Handle::kTopRight;
  const bool bottom =
      handle == Handle::kBottomLeft || handle == Handle::kBottom || handle == Handle::kBottomRight;
  if (left) r.x_min_m = to.x();
  if (right) r.x_max_m = to.x();
  if (top) r.y_max_m = to.y();
  if (bottom) r.y_min_m = to.y();
  return r.normalized();
}

}  // namespace floorcue::editor
