#pragma once

#include <array>

#include "core/map/geometry.hpp"

namespace floorcue::editor {

// The eight grab handles of a rectangle, clockwise from the top-left corner (world "top" =
// larger y, as the user sees it).
enum class Handle { kTopLeft, kTop, kTopRight, kRight, kBottomRight, kBottom, kBottomLeft, kLeft };
inline constexpr int kHandleCount = 8;

[[nodiscard]] std::array<Point2, kHandleCount> handle_points(const Rect& rect);
// `rect` (normalized) with the edges that `handle` grabs moved to `to`; the result is
// normalized, so dragging an edge past the opposite one flips the rectangle.
[[nodiscard]] Rect resize_rect(const Rect& rect, Handle handle, const Point2& to);

}  // namespace floorcue::editor
