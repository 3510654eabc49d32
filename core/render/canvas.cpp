#include "core/render/canvas.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <opencv2/imgproc.hpp>

#include "core/common/error.hpp"

namespace floorcue {

namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr int kShift = 4;  // sub-pixel bits for OpenCV's rasterizers
constexpr double kSubpixel = 1 << kShift;
constexpr double kMaxCoordPx = 1 << 22;  // keeps fixed-point coordinates inside int
constexpr long long kMaxCanvasPixels = 120'000'000;

cv::Vec3b bgr(const Rgb& c) { return {c.b, c.g, c.r}; }
cv::Scalar bgr_scalar(const Rgb& c) {
  return {static_cast<double>(c.b), static_cast<double>(c.g), static_cast<double>(c.r)};
}

uint8_t mix(int c, int under, int a) { return static_cast<uint8_t>((c * a + under * (255 - a) + 127) / 255); }

double clamp_px(double v) { return std::clamp(v, -kMaxCoordPx, kMaxCoordPx); }

// First pixel index whose centre is at or right of the continuous coordinate v.
int first_pixel_from(double v) { return static_cast<int>(std::ceil(clamp_px(v) - 0.5)); }

// OpenCV's rasterizers put pixel centres on integers; ours are at +0.5.
cv::Point fixed_point(const Eigen::Vector2d& px, cv::Point roi_origin) {
  return {static_cast<int>(std::lround((clamp_px(px.x()) - 0.5 - roi_origin.x) * kSubpixel)),
          static_cast<int>(std::lround((clamp_px(px.y()) - 0.5 - roi_origin.y) * kSubpixel))};
}

bool all_finite(const std::vector<Eigen::Vector2d>& pts) {
  return std::all_of(pts.begin(), pts.end(), [](const Eigen::Vector2d& p) { return p.allFinite(); });
}

// Bounding box of `pts` grown by `grow_px`, clipped to the image (may be empty).
cv::Rect bounds_px(const std::vector<Eigen::Vector2d>& pts, double grow_px, const cv::Size& image) {
  double x0 = kMaxCoordPx, y0 = kMaxCoordPx, x1 = -kMaxCoordPx, y1 = -kMaxCoordPx;
  for (const Eigen::Vector2d& p : pts) {
    x0 = std::min(x0, clamp_px(p.x()));
    y0 = std::min(y0, clamp_px(p.y()));
    x1 = std::max(x1, clamp_px(p.x()));
    y1 = std::max(y1, clamp_px(p.y()));
  }
  const int left = static_cast<int>(std::floor(x0 - grow_px));
  const int top = static_cast<int>(std::floor(y0 - grow_px));
  const int right = static_cast<int>(std::ceil(x1 + grow_px));
  const int bottom = static_cast<int>(std::ceil(y1 + grow_px));
  return cv::Rect(left, top, std::max(0, right - left), std::max(0, bottom - top)) &
         cv::Rect(0, 0, image.width, image.height);
}

// Pixels of `roi` whose centres lie inside the polygon (even-odd rule, as geometry.hpp's
// contains()): a scanline through the row's centres, spans [x_k, x_k+1) between crossings.
cv::Mat polygon_mask(const std::vector<Eigen::Vector2d>& pts, const cv::Rect& roi) {
  cv::Mat mask = cv::Mat::zeros(roi.height, roi.width, CV_8U);
  std::vector<double> xs;
  for (int row = 0; row < roi.height; ++row) {
    const double y = roi.y + row + 0.5;
    xs.clear();
    for (size_t i = 0, n = pts.size(), j = n - 1; i < n; j = i++) {
      const Eigen::Vector2d& a = pts[i];
      const Eigen::Vector2d& b = pts[j];
      if ((a.y() > y) != (b.y() > y)) xs.push_back(a.x() + (b.x() - a.x()) * (y - a.y()) / (b.y() - a.y()));
    }
    std::sort(xs.begin(), xs.end());
    for (size_t k = 0; k + 1 < xs.size(); k += 2) {
      const int from = std::max(first_pixel_from(xs[k]) - roi.x, 0);
      const int to = std::min(first_pixel_from(xs[k + 1]) - roi.x, roi.width);
      for (int col = from; col < to; ++col) mask.at<uint8_t>(row, col) = 255;
    }
  }
  return mask;
}

}  // namespace

uint8_t alpha_from_opacity(double opacity) {
  if (!(opacity > 0.0)) return 0;  // also NaN
  return static_cast<uint8_t>(std::lround(std::min(opacity, 1.0) * 255.0));
}

Rgb blend_over(const Rgba& c, const Rgb& under) {
  return {mix(c.r, under.r, c.a), mix(c.g, under.g, c.a), mix(c.b, under.b, c.a)};
}

std::string hershey_text(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
      continue;
    }
    out += '?';
    if (c >= 0xc0) {  // skip the continuation bytes of a UTF-8 sequence
      while (i + 1 < text.size() && (static_cast<unsigned char>(text[i + 1]) & 0xc0) == 0x80) ++i;
    }
  }
  return out;
}

Canvas::Canvas(const OccupancyGrid& frame, int scale, Margins margins, Rgb background)
    : width_cells_(frame.width_px()),
      height_cells_(frame.height_px()),
      resolution_m_per_px_(frame.resolution_m_per_px()),
      origin_m_(frame.origin_m()),
      scale_(scale),
      margins_(margins) {
  if (scale < 1) throw Error("canvas scale must be at least 1, got " + std::to_string(scale));
  if (frame.empty() || !(frame.resolution_m_per_px() > 0.0))
    throw Error("canvas needs a non-empty floor plan");
  if (std::min({margins.left_px, margins.top_px, margins.right_px, margins.bottom_px}) < 0) {
    throw Error("canvas margins must not be negative");
  }
  const long long w = static_cast<long long>(width_cells_) * scale + margins.left_px + margins.right_px;
  const long long h = static_cast<long long>(height_cells_) * scale + margins.top_px + margins.bottom_px;
  if (w * h > kMaxCanvasPixels) {
    throw Error("picture of " + std::to_string(w) + " x " + std::to_string(h) + " px is too large (limit " +
                std::to_string(kMaxCanvasPixels / 1'000'000) + " Mpx); use a smaller scale");
  }
  image_ = cv::Mat(static_cast<int>(h), static_cast<int>(w), CV_8UC3, bgr_scalar(background));
}

cv::Rect Canvas::map_area_px() const {
  return {margins_.left_px, margins_.top_px, width_cells_ * scale_, height_cells_ * scale_};
}

Eigen::Vector2d Canvas::to_px(const Point2& p) const {
  const double col = (p.x() - origin_m_.x()) / resolution_m_per_px_;
  const double row = height_cells_ - (p.y() - origin_m_.y()) / resolution_m_per_px_;
  return {margins_.left_px + col * scale_, margins_.top_px + row * scale_};
}

Point2 Canvas::to_world(const Eigen::Vector2d& px) const {
  const double col = (px.x() - margins_.left_px) / scale_;
  const double row = (px.y() - margins_.top_px) / scale_;
  return {origin_m_.x() + col * resolution_m_per_px_,
          origin_m_.y() + (height_cells_ - row) * resolution_m_per_px_};
}

void Canvas::draw_floor_plan(const OccupancyGrid& grid, const FloorPlanStyle& style) {
  if (grid.width_px() != width_cells_ || grid.height_px() != height_cells_) {
    throw Error("floor plan of " + std::to_string(grid.width_px()) + " x " +
                std::to_string(grid.height_px()) + " px does not match the canvas frame of " +
                std::to_string(width_cells_) + " x " + std::to_string(height_cells_) + " px");
  }
  const cv::Vec3b colors[] = {bgr(style.free), bgr(style.occupied), bgr(style.unknown)};
  for (int row = 0; row < height_cells_; ++row) {
    for (int col = 0; col < width_cells_; ++col) {
      const CellState state = grid.state(col, row);
      if (state == CellState::kFree && !style.paint_free) continue;
      const cv::Vec3b c = colors[static_cast<int>(state)];
      const int x0 = margins_.left_px + col * scale_;
      const int y0 = margins_.top_px + row * scale_;
      for (int y = y0; y < y0 + scale_; ++y) {
        auto* line = image_.ptr<cv::Vec3b>(y);
        std::fill(line + x0, line + x0 + scale_, c);
      }
    }
  }
}

void Canvas::overlay_cells(const cv::Mat& rgba_cells) {
  if (rgba_cells.type() != CV_8UC4 || rgba_cells.cols != width_cells_ || rgba_cells.rows != height_cells_) {
    throw Error("overlay must be a " + std::to_string(width_cells_) + " x " + std::to_string(height_cells_) +
                " RGBA image (CV_8UC4)");
  }
  for (int row = 0; row < height_cells_; ++row) {
    for (int col = 0; col < width_cells_; ++col) {
      const cv::Vec4b v = rgba_cells.at<cv::Vec4b>(row, col);
      if (v[3] == 0) continue;
      fill_rect_px({margins_.left_px + col * scale_, margins_.top_px + row * scale_, scale_, scale_},
                   {v[0], v[1], v[2], v[3]});
    }
  }
}

void Canvas::fill_polygon(const Polygon& polygon, const Rgba& color) {
  if (polygon.size() < 3 || color.a == 0) return;
  std::vector<Eigen::Vector2d> pts;
  for (const Point2& p : polygon) pts.push_back(to_px(p));
  if (!all_finite(pts)) return;
  const cv::Rect roi = bounds_px(pts, 1.0, image_.size());
  if (roi.empty()) return;
  blend_mask(polygon_mask(pts, roi), roi.tl(), color);
}

void Canvas::outline_polygon(const Polygon& polygon, const Rgba& color, int thickness_px) {
  std::vector<Eigen::Vector2d> pts;
  for (const Point2& p : polygon) pts.push_back(to_px(p));
  polyline_px(pts, color, thickness_px, true);
}

namespace {

// The pixels of `canvas` a map rectangle covers (those whose centre lies inside); nullopt when
// its corners are not finite.
std::optional<cv::Rect> rect_px(const Canvas& canvas, const Rect& rect) {
  const Rect r = rect.normalized();
  const Eigen::Vector2d tl = canvas.to_px({r.x_min_m, r.y_max_m});
  const Eigen::Vector2d br = canvas.to_px({r.x_max_m, r.y_min_m});
  if (!tl.allFinite() || !br.allFinite()) return std::nullopt;
  const int x0 = first_pixel_from(tl.x());
  const int y0 = first_pixel_from(tl.y());
  return cv::Rect(x0, y0, first_pixel_from(br.x()) - x0, first_pixel_from(br.y()) - y0);
}

}  // namespace

void Canvas::fill_rect(const Rect& rect, const Rgba& color) {
  if (const auto px = rect_px(*this, rect)) fill_rect_px(*px, color);
}

void Canvas::outline_rect(const Rect& rect, const Rgba& color, int thickness_px) {
  // Crisp bands just inside the filled pixels (an antialiased line on a pixel edge would blur
  // over two pixels); at least one pixel wide and high, so thin objects stay visible.
  if (const auto px = rect_px(*this, rect)) {
    outline_rect_px({px->x, px->y, std::max(1, px->width), std::max(1, px->height)}, color, thickness_px);
  }
}

void Canvas::polyline(const std::vector<Point2>& points, const Rgba& color, int thickness_px) {
  std::vector<Eigen::Vector2d> pts;
  for (const Point2& p : points) pts.push_back(to_px(p));
  polyline_px(pts, color, thickness_px, false);
}

void Canvas::line(const Point2& a, const Point2& b, const Rgba& color, int thickness_px) {
  polyline({a, b}, color, thickness_px);
}

void Canvas::arrow(const Point2& from, const Point2& to, const Rgba& color, int thickness_px, int head_px) {
  const Eigen::Vector2d a = to_px(from);
  const Eigen::Vector2d b = to_px(to);
  const double length = (b - a).norm();
  if (!std::isfinite(length) || length <= 0.0) return;
  const Eigen::Vector2d dir = (b - a) / length;
  const Eigen::Vector2d normal(-dir.y(), dir.x());
  const double head = std::min<double>(head_px, length);
  const Eigen::Vector2d base = b - dir * head;
  polyline_px({a, base + dir * 0.5}, color, thickness_px, false);
  // Head: a filled triangle about 50 degrees wide.
  const std::vector<Eigen::Vector2d> tri = {b, base + normal * head * 0.45, base - normal * head * 0.45};
  const cv::Rect roi = bounds_px(tri, 2.0, image_.size());
  if (roi.empty()) return;
  cv::Mat mask = cv::Mat::zeros(roi.size(), CV_8U);
  std::vector<cv::Point> cv_pts;
  for (const Eigen::Vector2d& p : tri) cv_pts.push_back(fixed_point(p, roi.tl()));
  cv::fillConvexPoly(mask, cv_pts, cv::Scalar(255), cv::LINE_AA, kShift);
  blend_mask(mask, roi.tl(), color);
}

void Canvas::circle(const Point2& center, double radius_px, const Rgba& color, int thickness_px) {
  const Eigen::Vector2d c = to_px(center);
  if (!c.allFinite() || !(radius_px > 0.0) || radius_px > kMaxCoordPx) return;
  const cv::Rect roi = bounds_px({c}, radius_px + std::max(thickness_px, 0) + 2.0, image_.size());
  if (roi.empty()) return;
  cv::Mat mask = cv::Mat::zeros(roi.size(), CV_8U);
  cv::circle(mask, fixed_point(c, roi.tl()), static_cast<int>(std::lround(radius_px * kSubpixel)),
             cv::Scalar(255), thickness_px < 0 ? cv::FILLED : thickness_px, cv::LINE_AA, kShift);
  blend_mask(mask, roi.tl(), color);
}

void Canvas::text(const Point2& anchor, const std::string& text, const TextStyle& style) {
  text_px(to_px(anchor), text, style);
}

void Canvas::fill_rect_px(const cv::Rect& rect, const Rgba& color) {
  const cv::Rect r = rect & cv::Rect(0, 0, image_.cols, image_.rows);
  if (r.empty() || color.a == 0) return;
  const cv::Vec3b c = bgr({color.r, color.g, color.b});
  for (int y = r.y; y < r.y + r.height; ++y) {
    auto* line = image_.ptr<cv::Vec3b>(y);
    for (int x = r.x; x < r.x + r.width; ++x) {
      for (int k = 0; k < 3; ++k) line[x][k] = mix(c[k], line[x][k], color.a);
    }
  }
}

void Canvas::outline_rect_px(const cv::Rect& rect, const Rgba& color, int thickness_px) {
  // Bands inside the rectangle, so the outline never grows it.
  const int t = std::max(1, std::min({thickness_px, rect.width / 2 + 1, rect.height / 2 + 1}));
  fill_rect_px({rect.x, rect.y, rect.width, t}, color);
  fill_rect_px({rect.x, rect.y + rect.height - t, rect.width, t}, color);
  fill_rect_px({rect.x, rect.y + t, t, rect.height - 2 * t}, color);
  fill_rect_px({rect.x + rect.width - t, rect.y + t, t, rect.height - 2 * t}, color);
}

void Canvas::polyline_px(const std::vector<Eigen::Vector2d>& points, const Rgba& color, int thickness_px,
                         bool closed) {
  if (points.size() < 2 || color.a == 0 || thickness_px < 1 || !all_finite(points)) return;
  const cv::Rect roi = bounds_px(points, thickness_px + 2.0, image_.size());
  if (roi.empty()) return;
  cv::Mat mask = cv::Mat::zeros(roi.size(), CV_8U);
  std::vector<cv::Point> cv_pts;
  for (const Eigen::Vector2d& p : points) cv_pts.push_back(fixed_point(p, roi.tl()));
  cv::polylines(mask, cv_pts, closed, cv::Scalar(255), thickness_px, cv::LINE_AA, kShift);
  blend_mask(mask, roi.tl(), color);
}

void Canvas::text_px(const Eigen::Vector2d& anchor, const std::string& text, const TextStyle& style) {
  if (!anchor.allFinite() || text.empty()) return;
  const std::string s = hershey_text(text);
  int baseline = 0;
  const cv::Size size = cv::getTextSize(s, kFont, style.font_scale, style.thickness_px, &baseline);
  double x = anchor.x();
  if (style.h_align == HAlign::kCenter) x -= size.width / 2.0;
  if (style.h_align == HAlign::kRight) x -= size.width;
  double y = anchor.y();  // baseline
  if (style.v_align == VAlign::kTop) y += size.height;
  if (style.v_align == VAlign::kMiddle) y += size.height / 2.0;
  const cv::Point origin(static_cast<int>(std::lround(clamp_px(x))),
                         static_cast<int>(std::lround(clamp_px(y))));
  if (style.halo) {
    cv::putText(image_, s, origin, kFont, style.font_scale, cv::Scalar(255, 255, 255), style.thickness_px + 2,
                cv::LINE_AA);
  }
  cv::putText(image_, s, origin, kFont, style.font_scale, bgr_scalar(style.color), style.thickness_px,
              cv::LINE_AA);
}

cv::Size Canvas::text_size(const std::string& text, const TextStyle& style) {
  int baseline = 0;
  const cv::Size size =
      cv::getTextSize(hershey_text(text), kFont, style.font_scale, style.thickness_px, &baseline);
  return {size.width, size.height + baseline};
}

Rgb Canvas::pixel(int x, int y) const {
  if (x < 0 || y < 0 || x >= image_.cols || y >= image_.rows) {
    throw Error("pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the canvas");
  }
  const cv::Vec3b v = image_.at<cv::Vec3b>(y, x);
  return {v[2], v[1], v[0]};
}

void Canvas::blend_mask(const cv::Mat& mask, cv::Point offset, const Rgba& color) {
  const cv::Vec3b c = bgr({color.r, color.g, color.b});
  for (int my = 0; my < mask.rows; ++my) {
    const int y = offset.y + my;
    if (y < 0 || y >= image_.rows) continue;
    const auto* m = mask.ptr<uint8_t>(my);
    auto* line = image_.ptr<cv::Vec3b>(y);
    for (int mx = 0; mx < mask.cols; ++mx) {
      const int x = offset.x + mx;
      if (m[mx] == 0 || x < 0 || x >= image_.cols) continue;
      const int a = (color.a * m[mx] + 127) / 255;
      for (int k = 0; k < 3; ++k) line[x][k] = mix(c[k], line[x][k], a);
    }
  }
}

}  // namespace floorcue
