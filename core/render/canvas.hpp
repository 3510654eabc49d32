#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "core/map/geometry.hpp"
#include "core/map/occupancy_grid.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue {

// A colour with opacity: a = 255 paints over, a = 0 leaves the picture as it is.
struct Rgba {
  uint8_t r = 0;
  uint8_t g = 0;
  uint8_t b = 0;
  uint8_t a = 255;
  friend bool operator==(const Rgba&, const Rgba&) = default;
};

[[nodiscard]] constexpr Rgba with_alpha(const Rgb& c, uint8_t a = 255) { return {c.r, c.g, c.b, a}; }
// Opacity in [0, 1] as the 0..255 alpha of Rgba (rounded; values outside are clamped).
[[nodiscard]] uint8_t alpha_from_opacity(double opacity);
// The colour `c` painted over `under` with c.a: (c * a + under * (255 - a) + 127) / 255 per channel,
// the exact integer formula every Canvas blend uses (so tests can compute expected pixels).
[[nodiscard]] Rgb blend_over(const Rgba& c, const Rgb& under);

// Empty space around the map area of a canvas, in image pixels (for titles, legends...).
struct Margins {
  int left_px = 0;
  int top_px = 0;
  int right_px = 0;
  int bottom_px = 0;
};

// How the cells of a floor plan are painted.
struct FloorPlanStyle {
  Rgb free{255, 255, 255};
  Rgb occupied{0, 0, 0};
  Rgb unknown{200, 200, 200};
  // false: free cells are left as they are, so walls can be painted again over room tints.
  bool paint_free = true;
};

enum class HAlign { kLeft, kCenter, kRight };
enum class VAlign { kTop, kMiddle, kBaseline };

// Text in OpenCV's Hershey simplex font (ASCII only; other characters become '?').
struct TextStyle {
  double font_scale = 0.5;  // 1.0 is about 22 px from baseline to the top of capitals
  int thickness_px = 1;
  Rgb color{0, 0, 0};
  bool halo = false;  // a white outline under the text, readable over a busy picture
  HAlign h_align = HAlign::kLeft;
  VAlign v_align = VAlign::kTop;
};

// A picture of one floor plan: world metres map to image pixels at `scale` image pixels per
// floor-plan cell, with margins around the map area. The pixel (x, y) covers the square
// [x, x+1) x [y, y+1) of continuous image coordinates; to_px() returns such coordinates, so a
// floor-plan cell (u, v) covers image pixels [left + u*scale, left + (u+1)*scale) and likewise
// in y. Shapes fill the pixels whose centres they contain; colours with alpha are blended with
// blend_over(). All drawing is integer arithmetic or OpenCV's deterministic rasterizers, so the
// same calls give the same pixels.
//
// For a plot that is not a map, use a frame OccupancyGrid(w, h, 1.0, {0, 0}): world units are
// then canvas pixels at scale 1 with y up from the bottom-left corner of the plot area.
class Canvas {
 public:
  // Only the geometry of `frame` (size, resolution, origin) is used, not its cells.
  Canvas(const OccupancyGrid& frame, int scale, Margins margins = {}, Rgb background = {255, 255, 255});

  [[nodiscard]] int width_px() const { return image_.cols; }
  [[nodiscard]] int height_px() const { return image_.rows; }
  [[nodiscard]] int scale() const { return scale_; }
  [[nodiscard]] double px_per_m() const { return scale_ / resolution_m_per_px_; }
  [[nodiscard]] const Margins& margins() const { return margins_; }
  // The image pixels covered by the floor plan.
  [[nodiscard]] cv::Rect map_area_px() const;

  // World metres -> continuous image coordinates (x right, y down) and back.
  [[nodiscard]] Eigen::Vector2d to_px(const Point2& p) const;
  [[nodiscard]] Point2 to_world(const Eigen::Vector2d& px) const;

  // Paints every cell of `grid` (which must have the frame's size) as a scale x scale block.
  void draw_floor_plan(const OccupancyGrid& grid, const FloorPlanStyle& style = {});
  // Blends a grid-sized CV_8UC4 image of RGBA cells over the map (heat maps, masks).
  void overlay_cells(const cv::Mat& rgba_cells);

  // World-space shapes. Fills use the pixel-centre rule; outlines and lines are antialiased
  // and `thickness_px` wide, except outline_rect: crisp bands inside the rectangle's pixels.
  void fill_polygon(const Polygon& polygon, const Rgba& color);
  void outline_polygon(const Polygon& polygon, const Rgba& color, int thickness_px = 1);
  void fill_rect(const Rect& rect, const Rgba& color);
  void outline_rect(const Rect& rect, const Rgba& color, int thickness_px = 1);
  void polyline(const std::vector<Point2>& points, const Rgba& color, int thickness_px = 1);
  void line(const Point2& a, const Point2& b, const Rgba& color, int thickness_px = 1);
  // A line from `from` to `to` with an arrow head at `to` of `head_px` pixels.
  void arrow(const Point2& from, const Point2& to, const Rgba& color, int thickness_px = 1, int head_px = 8);
  // thickness_px < 0 fills the disc.
  void circle(const Point2& center, double radius_px, const Rgba& color, int thickness_px = -1);
  void text(const Point2& anchor, const std::string& text, const TextStyle& style);

  // Pixel-space versions for layout outside the map (legends, titles, plot axes).
  void fill_rect_px(const cv::Rect& rect, const Rgba& color);
  void outline_rect_px(const cv::Rect& rect, const Rgba& color, int thickness_px = 1);
  void polyline_px(const std::vector<Eigen::Vector2d>& points, const Rgba& color, int thickness_px,
                   bool closed);
  void text_px(const Eigen::Vector2d& anchor, const std::string& text, const TextStyle& style);
  // Width and height (baseline to top of capitals, plus the descent below the baseline).
  [[nodiscard]] static cv::Size text_size(const std::string& text, const TextStyle& style);

  [[nodiscard]] Rgb pixel(int x, int y) const;
  // BGR, 8 bits per channel (OpenCV's order; encode_png writes it as RGB).
  [[nodiscard]] const cv::Mat& image() const { return image_; }

 private:
  // Blends `color` where `mask` (CV_8U) is set, weighted by mask / 255; mask pixel (0, 0) is
  // image pixel `offset`. Parts outside the image are ignored.
  void blend_mask(const cv::Mat& mask, cv::Point offset, const Rgba& color);

  int width_cells_;
  int height_cells_;
  double resolution_m_per_px_;
  Point2 origin_m_;
  int scale_;
  Margins margins_;
  cv::Mat image_;
};

// Replaces characters Hershey fonts cannot draw (anything outside printable ASCII; a UTF-8
// sequence counts as one character) with '?'.
[[nodiscard]] std::string hershey_text(const std::string& text);

}  // namespace floorcue
