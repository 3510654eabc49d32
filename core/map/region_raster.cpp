#include "core/map/region_raster.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include <opencv2/imgproc.hpp>

#include "core/common/error.hpp"

namespace floorcue {

namespace {

using Lattice = cv::Point;  // a pixel-corner lattice point (column, row), row 0 at the top

// Pixels and bounding box of one label value.
struct LabelExtent {
  int count = 0;
  int col_min = 0;
  int row_min = 0;
  int col_max = 0;
  int row_max = 0;
};

std::map<int, LabelExtent> label_extents(const cv::Mat& labels) {
  std::map<int, LabelExtent> extents;
  for (int row = 0; row < labels.rows; ++row) {
    const int* line = labels.ptr<int>(row);
    for (int col = 0; col < labels.cols; ++col) {
      if (line[col] <= 0) continue;
      auto [it, inserted] = extents.try_emplace(line[col], LabelExtent{0, col, row, col, row});
      LabelExtent& e = it->second;
      ++e.count;
      e.col_min = std::min(e.col_min, col);
      e.col_max = std::max(e.col_max, col);
      e.row_min = std::min(e.row_min, row);
      e.row_max = std::max(e.row_max, row);
    }
  }
  return extents;
}

// Binary mask (0/1) of `label` over `roi`, with a one-pixel frame of 0 around it so that
// every lattice point of the region's outline lies inside the mask.
cv::Mat padded_mask(const cv::Mat& labels, const cv::Rect& roi, int label) {
  cv::Mat mask = (labels(roi) == label) / 255;
  cv::Mat padded;
  cv::copyMakeBorder(mask, padded, 1, 1, 1, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  return padded;
}

// The largest 4-connected piece of `mask` (0/1, CV_8U) as a 0/1 mask; sets `pieces`.
cv::Mat largest_piece(const cv::Mat& mask, int& pieces) {
  cv::Mat components;
  cv::Mat stats;
  cv::Mat centroids;
  const int n = cv::connectedComponentsWithStats(mask, components, stats, centroids, 4, CV_32S);
  pieces = n - 1;
  int best = 1;
  for (int i = 2; i < n; ++i) {
    if (stats.at<int>(i, cv::CC_STAT_AREA) > stats.at<int>(best, cv::CC_STAT_AREA)) best = i;
  }
  cv::Mat piece = (components == best) / 255;
  return piece;
}

bool is_set(const cv::Mat& mask, int col, int row) {
  return col >= 0 && row >= 0 && col < mask.cols && row < mask.rows && mask.at<uchar>(row, col) != 0;
}

// The pixel whose lattice cell spans `v` + [0,1]·a + [0,1]·b (a, b orthogonal unit steps).
bool cell_set(const cv::Mat& mask, Lattice v, Lattice a, Lattice b) {
  return is_set(mask, v.x + std::min(a.x, 0) + std::min(b.x, 0), v.y + std::min(a.y, 0) + std::min(b.y, 0));
}

// Crack outline of the 4-connected piece in `mask` that holds its first pixel in row-major
// order. Walks the pixel edges with the piece on the left in world coordinates (y up), i.e.
// counter-clockwise; at a corner where two piece pixels touch only diagonally it turns
// around the pixel it is following, so diagonal neighbours stay apart. Only corners (where
// the direction changes) are recorded, so there are no collinear vertices.
std::vector<Lattice> trace_outline(const cv::Mat& mask) {
  Lattice first{-1, -1};
  for (int row = 0; row < mask.rows && first.y < 0; ++row) {
    for (int col = 0; col < mask.cols; ++col) {
      if (mask.at<uchar>(row, col) == 0) continue;
      first = {col, row};
      break;
    }
  }
  const Lattice start = first;  // top-left corner of the first pixel: always a corner
  Lattice v = start;
  Lattice d{0, 1};  // down the first pixel's left edge
  std::vector<Lattice> outline{start};
  const size_t max_steps = 4 * static_cast<size_t>(cv::countNonZero(mask)) + 4;
  for (size_t step = 0; step < max_steps; ++step) {
    v += d;
    if (v == start) break;
    const Lattice side{d.y, -d.x};  // where the followed pixel lies
    Lattice next = d;
    if (!cell_set(mask, v, d, side)) {
      next = side;  // wrap around the followed pixel (also at diagonal-only corners)
    } else if (cell_set(mask, v, d, -side)) {
      next = -side;
    }
    if (next != d) outline.push_back(v);
    d = next;
  }
  return outline;
}

// Holes of `piece` (0/1 mask with a zero frame): 8-connected areas of non-piece pixels that do
// not reach the frame. Returns {count, pixels}.
std::pair<int, int> holes_of(const cv::Mat& piece) {
  cv::Mat outside = piece == 0;
  cv::Mat components;
  cv::Mat stats;
  cv::Mat centroids;
  const int n = cv::connectedComponentsWithStats(outside, components, stats, centroids, 8, CV_32S);
  const int frame = components.at<int>(0, 0);
  int count = 0;
  int pixels = 0;
  for (int i = 1; i < n; ++i) {
    if (i == frame) continue;
    ++count;
    pixels += stats.at<int>(i, cv::CC_STAT_AREA);
  }
  return {count, pixels};
}

double distance_to_segment(const Point2& p, const Point2& a, const Point2& b) {
  const Point2 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0.0) return (p - a).norm();
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

// Douglas-Peucker on points[first..last]: marks the points to keep in `keep`.
void douglas_peucker(const Polygon& points, size_t first, size_t last, double tolerance,
                     std::vector<bool>& keep) {
  if (last <= first + 1) return;
  double worst = -1.0;
  size_t worst_i = first;
  for (size_t i = first + 1; i < last; ++i) {
    const double dist = distance_to_segment(points[i], points[first], points[last]);
    if (dist > worst) {
      worst = dist;
      worst_i = i;
    }
  }
  if (worst <= tolerance) return;
  keep[worst_i] = true;
  douglas_peucker(points, first, worst_i, tolerance, keep);
  douglas_peucker(points, worst_i, last, tolerance, keep);
}

// Closed-polygon Douglas-Peucker: anchored at vertex 0 and the vertex farthest from it.
Polygon simplify_closed(const Polygon& polygon, double tolerance_m) {
  if (polygon.size() <= 3) return polygon;
  size_t far = 1;
  for (size_t i = 2; i < polygon.size(); ++i) {
    if ((polygon[i] - polygon[0]).norm() > (polygon[far] - polygon[0]).norm()) far = i;
  }
  Polygon ring = polygon;
  ring.push_back(polygon[0]);
  std::vector<bool> keep(ring.size(), false);
  keep[0] = keep[far] = true;
  douglas_peucker(ring, 0, far, tolerance_m, keep);
  douglas_peucker(ring, far, ring.size() - 1, tolerance_m, keep);
  Polygon out;
  for (size_t i = 0; i + 1 < ring.size(); ++i) {
    if (keep[i]) out.push_back(ring[i]);
  }
  return out.size() >= 3 ? out : polygon;
}

LabelPolygon polygon_of_label(const cv::Mat& labels, const OccupancyGrid& grid, int label,
                              const LabelExtent& e, double simplify_tolerance_m) {
  const cv::Rect roi(e.col_min, e.row_min, e.col_max - e.col_min + 1, e.row_max - e.row_min + 1);
  int pieces = 0;
  const cv::Mat piece = largest_piece(padded_mask(labels, roi, label), pieces);
  LabelPolygon out;
  out.label = label;
  out.pixel_count = e.count;
  out.piece_count = pieces;
  out.dropped_pixels = e.count - cv::countNonZero(piece);
  std::tie(out.hole_count, out.hole_pixels) = holes_of(piece);
  for (const Lattice& p : trace_outline(piece)) {
    // Mask coordinates are offset by the ROI and by the one-pixel frame.
    out.polygon.push_back(grid.corner(p.x + roi.x - 1, p.y + roi.y - 1));
  }
  if (simplify_tolerance_m > 0.0) out.polygon = simplify_closed(out.polygon, simplify_tolerance_m);
  return out;
}

// Paints the pixels of `row` whose centre x lies in [x_from, x_to).
void paint_span(cv::Mat& out, int row, double x_from, double x_to, const OccupancyGrid& grid, int value) {
  const double first = std::floor((x_from - grid.origin_m().x()) / grid.resolution_m_per_px() - 0.5);
  int col = static_cast<int>(std::clamp(first, 0.0, static_cast<double>(out.cols)));
  int* line = out.ptr<int>(row);
  for (; col < out.cols; ++col) {
    const double xc = grid.cell_center(col, row).x();
    if (xc >= x_to) break;
    if (xc >= x_from) line[col] = value;
  }
}

// Even-odd scanline fill through pixel centres; the crossing formula is contains()'s, so a
// pixel is painted exactly when contains(polygon, centre) holds.
void paint_polygon(cv::Mat& out, const Polygon& polygon, const OccupancyGrid& grid, int value) {
  if (polygon.size() < 3) return;
  std::vector<double> crossings;
  for (int row = 0; row < out.rows; ++row) {
    const double y = grid.cell_center(0, row).y();
    crossings.clear();
    for (size_t i = 0, n = polygon.size(), j = n - 1; i < n; j = i++) {
      const Point2& a = polygon[i];
      const Point2& b = polygon[j];
      if ((a.y() > y) != (b.y() > y))
        crossings.push_back((b.x() - a.x()) * (y - a.y()) / (b.y() - a.y()) + a.x());
    }
    std::sort(crossings.begin(), crossings.end());
    for (size_t k = 0; k + 1 < crossings.size(); k += 2) {
      paint_span(out, row, crossings[k], crossings[k + 1], grid, value);
    }
  }
}

}  // namespace

std::vector<LabelPolygon> polygons_from_labels(const cv::Mat& labels, const OccupancyGrid& grid,
                                               double simplify_tolerance_m) {
  if (labels.type() != CV_32S) throw Error("label image must hold 32-bit integer labels (CV_32S)");
  if (labels.cols != grid.width_px() || labels.rows != grid.height_px()) {
    throw Error("label image is " + std::to_string(labels.cols) + " x " + std::to_string(labels.rows) +
                " px but the floor plan is " + std::to_string(grid.width_px()) + " x " +
                std::to_string(grid.height_px()) + " px");
  }
  std::vector<LabelPolygon> out;
  for (const auto& [label, extent] : label_extents(labels)) {
    out.push_back(polygon_of_label(labels, grid, label, extent, simplify_tolerance_m));
  }
  return out;
}

cv::Mat rasterize_polygons(const std::vector<std::pair<int, Polygon>>& polygons, const OccupancyGrid& grid) {
  cv::Mat out(grid.height_px(), grid.width_px(), CV_32S, cv::Scalar(0));
  for (const auto& [value, polygon] : polygons) paint_polygon(out, polygon, grid, value);
  return out;
}

cv::Mat rasterize_rooms(const Level& level, RoomLabelValue value) {
  const OccupancyGrid& grid = level.floor_plan.grid;
  if (grid.empty()) return {};
  std::vector<std::pair<int, Polygon>> polygons;
  for (size_t i = 0; i < level.rooms.size(); ++i) {
    const Room& room = level.rooms[i];
    const int v = value == RoomLabelValue::kIndexPlusOne ? static_cast<int>(i) + 1 : room.id;
    polygons.emplace_back(v, room.region);
  }
  return rasterize_polygons(polygons, grid);
}

}  // namespace floorcue
