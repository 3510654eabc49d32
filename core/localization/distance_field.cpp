#include "core/localization/distance_field.hpp"

#include <cmath>
#include <limits>

namespace floorcue {

namespace {

constexpr double kFar = 1e20;  // "no obstacle" in squared cells

bool is_obstacle(const OccupancyGrid& grid, int col, int row, EdtObstacles mode) {
  if (grid.state(col, row) != CellState::kOccupied) return false;
  if (mode == EdtObstacles::kOccupied) return true;
  constexpr int kDc[4] = {1, -1, 0, 0};
  constexpr int kDr[4] = {0, 0, 1, -1};
  for (int k = 0; k < 4; ++k) {
    const int c = col + kDc[k];
    const int r = row + kDr[k];
    if (!grid.contains(c, r) || grid.state(c, r) != CellState::kOccupied) return true;
  }
  return false;
}

}  // namespace

void squared_distance_transform_1d(const std::vector<double>& f, std::vector<double>& d) {
  const int n = static_cast<int>(f.size());
  d.assign(f.size(), kFar);
  std::vector<int> v(f.size());           // parabola vertices of the lower envelope
  std::vector<double> z(f.size() + 1);    // boundaries between them
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[static_cast<size_t>(q)] >= kFar) continue;
    double s = 0.0;
    while (k >= 0) {
      const int p = v[static_cast<size_t>(k)];
      const double qd = q;
      const double pd = p;
      s = ((f[static_cast<size_t>(q)] + qd * qd) - (f[static_cast<size_t>(p)] + pd * pd)) / (2.0 * (qd - pd));
      if (s > z[static_cast<size_t>(k)]) break;
      --k;
    }
    ++k;
    v[static_cast<size_t>(k)] = q;
    z[static_cast<size_t>(k)] = k == 0 ? -std::numeric_limits<double>::infinity() : s;
    z[static_cast<size_t>(k) + 1] = std::numeric_limits<double>::infinity();
  }
  if (k < 0) return;  // no finite value: everything stays far
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[static_cast<size_t>(j) + 1] < q) ++j;
    const int p = v[static_cast<size_t>(j)];
    const double dq = q - p;
    d[static_cast<size_t>(q)] = dq * dq + f[static_cast<size_t>(p)];
  }
}

DistanceField DistanceField::build(const OccupancyGrid& grid, EdtObstacles obstacles) {
  DistanceField out;
  out.width_ = grid.width_px();
  out.height_ = grid.height_px();
  const auto w = static_cast<size_t>(out.width_);
  const auto h = static_cast<size_t>(out.height_);
  std::vector<double> sq(w * h, kFar);
  for (int row = 0; row < out.height_; ++row) {
    for (int col = 0; col < out.width_; ++col) {
      if (is_obstacle(grid, col, row, obstacles)) sq[static_cast<size_t>(row) * w + static_cast<size_t>(col)] = 0.0;
    }
  }
  // Columns first, then rows (the transform is separable).
  std::vector<double> f(h);
  std::vector<double> d;
  for (size_t col = 0; col < w; ++col) {
    for (size_t row = 0; row < h; ++row) f[row] = sq[row * w + col];
    squared_distance_transform_1d(f, d);
    for (size_t row = 0; row < h; ++row) sq[row * w + col] = d[row];
  }
  f.resize(w);
  const double res = grid.resolution_m_per_px();
  out.distance_m_.resize(w * h);
  for (size_t row = 0; row < h; ++row) {
    for (size_t col = 0; col < w; ++col) f[col] = sq[row * w + col];
    squared_distance_transform_1d(f, d);
    for (size_t col = 0; col < w; ++col) {
      out.distance_m_[row * w + col] =
          d[col] >= kFar / 2 ? std::numeric_limits<float>::infinity() : static_cast<float>(std::sqrt(d[col]) * res);
    }
  }
  return out;
}

}  // namespace floorcue
