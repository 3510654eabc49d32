#include "core/cad/cad_raster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/common/error.hpp"

namespace floorcue {

namespace {

// Values this close to a whole number of cells are taken as that number (rounding error).
constexpr double kSnapTolerance = 1e-6;
// How far inside a segment its end cells are looked up, in cells (see the header comment).
constexpr double kEndInset = 1e-7;

}  // namespace

OccupancyGrid make_cad_frame(const Rect& extent_m, double resolution_m_per_px, double margin_m,
                             int64_t max_cells) {
  if (!(resolution_m_per_px > 0.0)) throw Error("the resolution must be positive");
  if (!extent_m.valid() && !(extent_m.x_min_m <= extent_m.x_max_m && extent_m.y_min_m <= extent_m.y_max_m)) {
    throw Error("the drawing has no extent");
  }
  const double margin = std::max(margin_m, resolution_m_per_px);  // at least one cell of outside
  const double r = resolution_m_per_px;
  const double i0 = std::floor((extent_m.x_min_m - margin) / r + kSnapTolerance);
  const double j0 = std::floor((extent_m.y_min_m - margin) / r + kSnapTolerance);
  const double i1 = std::ceil((extent_m.x_max_m + margin) / r - kSnapTolerance);
  const double j1 = std::ceil((extent_m.y_max_m + margin) / r - kSnapTolerance);
  const double cells = (i1 - i0) * (j1 - j0);
  if (cells > static_cast<double>(max_cells)) {
    throw Error("the floor plan would be " + std::to_string(static_cast<int64_t>(i1 - i0)) + " x " +
                std::to_string(static_cast<int64_t>(j1 - j0)) + " cells at " + std::to_string(r) +
                " m/px (more than " + std::to_string(max_cells) +
                "); choose a coarser --resolution, or check --units and the wall layers");
  }
  return OccupancyGrid(static_cast<int>(i1 - i0), static_cast<int>(j1 - j0), r, {i0 * r, j0 * r}, -1);
}

CellPainter::CellPainter(const OccupancyGrid& frame, cv::Mat& mask, uint8_t value)
    : frame_(frame), mask_(mask), value_(value) {
  if (mask_.empty()) mask_ = cv::Mat::zeros(frame.height_px(), frame.width_px(), CV_8U);
}

Eigen::Vector2d CellPainter::to_px(const Point2& p) const {
  // Snapped to cell lines within rounding error, so that geometry on a cell line (0.1 m at
  // 0.05 m per cell) falls on the same side whatever the rounding of the division.
  Eigen::Vector2d v = (p - frame_.origin_m()) / frame_.resolution_m_per_px();
  for (int k = 0; k < 2; ++k) {
    if (std::abs(v[k] - std::round(v[k])) < kSnapTolerance) v[k] = std::round(v[k]);
  }
  return v;
}

void CellPainter::mark(int col, int up_row) {
  const int row = frame_.height_px() - 1 - up_row;
  if (frame_.contains(col, row)) mask_.at<uint8_t>(row, col) = value_;
}

// Amanatides & Woo grid traversal; through an exact corner it steps diagonally (8-connected).
void CellPainter::traverse(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double length = d.norm();
  if (length == 0.0) {
    mark(static_cast<int>(std::floor(a.x())), static_cast<int>(std::floor(a.y())));
    return;
  }
  const Eigen::Vector2d inset = d / length * kEndInset;
  int i = static_cast<int>(std::floor(a.x() + inset.x()));
  int j = static_cast<int>(std::floor(a.y() + inset.y()));
  const int end_i = static_cast<int>(std::floor(b.x() - inset.x()));
  const int end_j = static_cast<int>(std::floor(b.y() - inset.y()));
  const int step_i = d.x() > 0 ? 1 : -1;
  const int step_j = d.y() > 0 ? 1 : -1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double t_max_i = d.x() != 0 ? ((step_i > 0 ? i + 1 : i) - a.x()) / d.x() : kInf;
  double t_max_j = d.y() != 0 ? ((step_j > 0 ? j + 1 : j) - a.y()) / d.y() : kInf;
  const double t_delta_i = d.x() != 0 ? std::abs(1.0 / d.x()) : kInf;
  const double t_delta_j = d.y() != 0 ? std::abs(1.0 / d.y()) : kInf;
  mark(i, j);
  for (int steps = std::abs(end_i - i) + std::abs(end_j - j); steps > 0 && (i != end_i || j != end_j); --steps) {
    if (t_max_i < t_max_j) {
      i += step_i;
      t_max_i += t_delta_i;
    } else if (t_max_j < t_max_i) {
      j += step_j;
      t_max_j += t_delta_j;
    } else {
      i += step_i;
      j += step_j;
      t_max_i += t_delta_i;
      t_max_j += t_delta_j;
    }
    mark(i, j);
  }
  mark(end_i, end_j);
}

// Centre rule, even-odd: the centre (i + 1/2, j + 1/2) of a cell is inside when a ray crosses
// the rings an odd number of times.
void CellPainter::fill_rings(const std::vector<std::vector<Eigen::Vector2d>>& rings) {
  double y_lo = std::numeric_limits<double>::infinity();
  double y_hi = -y_lo;
  for (const auto& ring : rings)
    for (const auto& p : ring) {
      y_lo = std::min(y_lo, p.y());
      y_hi = std::max(y_hi, p.y());
    }
  if (!(y_lo <= y_hi)) return;
  const int j_lo = std::max(0, static_cast<int>(std::floor(y_lo - 0.5)));
  const int j_hi = std::min(frame_.height_px() - 1, static_cast<int>(std::ceil(y_hi)));
  std::vector<double> xs;
  for (int j = j_lo; j <= j_hi; ++j) {
    const double yc = j + 0.5;
    xs.clear();
    for (const auto& ring : rings) {
      for (size_t k = 0; k < ring.size(); ++k) {
        const Eigen::Vector2d& p = ring[k];
        const Eigen::Vector2d& q = ring[(k + 1) % ring.size()];
        if ((p.y() <= yc) != (q.y() <= yc)) xs.push_back(p.x() + (yc - p.y()) * (q.x() - p.x()) / (q.y() - p.y()));
      }
    }
    std::sort(xs.begin(), xs.end());
    for (size_t k = 0; k + 1 < xs.size(); k += 2) {
      const int i0 = std::max(0, static_cast<int>(std::ceil(xs[k] - 0.5)));
      const int i1 = std::min(frame_.width_px(), static_cast<int>(std::ceil(xs[k + 1] - 0.5)));
      for (int i = i0; i < i1; ++i) mark(i, j);
    }
  }
}

void CellPainter::disc(const Eigen::Vector2d& c, double radius_px) {
  const int j0 = static_cast<int>(std::floor(c.y() - radius_px - 0.5));
  const int j1 = static_cast<int>(std::ceil(c.y() + radius_px));
  for (int j = j0; j <= j1; ++j) {
    const double dy = j + 0.5 - c.y();
    if (std::abs(dy) > radius_px) continue;
    const double half = std::sqrt(radius_px * radius_px - dy * dy);
    for (int i = static_cast<int>(std::ceil(c.x() - half - 0.5)); i + 0.5 <= c.x() + half; ++i) mark(i, j);
  }
}

void CellPainter::line(const std::vector<Point2>& path_m, double width_m) {
  std::vector<Eigen::Vector2d> px;
  px.reserve(path_m.size());
  for (const Point2& p : path_m) px.push_back(to_px(p));
  for (size_t k = 0; k + 1 < px.size(); ++k) traverse(px[k], px[k + 1]);
  if (px.size() == 1) traverse(px[0], px[0]);
  const double half = width_m / 2.0 / frame_.resolution_m_per_px();
  if (!(half > 0.0)) return;
  for (size_t k = 0; k + 1 < px.size(); ++k) {
    const Eigen::Vector2d d = px[k + 1] - px[k];
    if (d.norm() == 0.0) continue;
    const Eigen::Vector2d n = Eigen::Vector2d(-d.y(), d.x()).normalized() * half;
    fill_rings({{px[k] + n, px[k + 1] + n, px[k + 1] - n, px[k] - n}});
  }
  const bool closed = px.size() > 2 && px.front() == px.back();
  for (size_t k = closed ? 0 : 1; k + 1 < px.size(); ++k) disc(px[k], half);
}

void CellPainter::area(const std::vector<std::vector<Point2>>& rings_m) {
  std::vector<std::vector<Eigen::Vector2d>> rings;
  for (const auto& ring : rings_m) {
    std::vector<Eigen::Vector2d> px;
    for (const Point2& p : ring) px.push_back(to_px(p));
    if (px.size() >= 3) rings.push_back(std::move(px));
  }
  fill_rings(rings);
  for (const auto& ring : rings) {
    for (size_t k = 0; k < ring.size(); ++k) {
      const Eigen::Vector2d& a = ring[k];
      const Eigen::Vector2d& b = ring[(k + 1) % ring.size()];
      // An edge along a cell line touches no cell's inside: the centre rule alone decides there.
      const bool on_cell_line = (a.x() == b.x() && a.x() == std::round(a.x())) ||
                                (a.y() == b.y() && a.y() == std::round(a.y()));
      if (!on_cell_line) traverse(a, b);
    }
  }
}

void CellPainter::rect(const Rect& rect_m) {
  const Rect r = rect_m.normalized();
  fill_rings({{to_px({r.x_min_m, r.y_min_m}), to_px({r.x_max_m, r.y_min_m}), to_px({r.x_max_m, r.y_max_m}),
               to_px({r.x_min_m, r.y_max_m})}});
}

}  // namespace floorcue
