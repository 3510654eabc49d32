#include "core/visibility/ray_march.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace floorcue {

std::vector<RayDirection> ray_directions(int bins) {
  std::vector<RayDirection> out(static_cast<size_t>(bins));
  for (int k = 0; k < bins; ++k) {
    const double angle = 2 * std::numbers::pi * k / bins;
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    RayDirection& d = out[static_cast<size_t>(k)];
    d.ax = std::llround(std::abs(c) * static_cast<double>(RayDirection::kScale));
    d.ay = std::llround(std::abs(s) * static_cast<double>(RayDirection::kScale));
    d.step_col = d.ax == 0 ? 0 : (c > 0 ? 1 : -1);
    d.step_row = d.ay == 0 ? 0 : (s > 0 ? -1 : 1);  // world +y is up, rows grow down
    const auto scale = static_cast<double>(RayDirection::kScale);
    if (d.ax != 0) d.half_x = scale / (2.0 * static_cast<double>(d.ax));
    if (d.ay != 0) d.half_y = scale / (2.0 * static_cast<double>(d.ay));
  }
  return out;
}

RayPath ray_path(const RayDirection& d, double range_cells, int max_steps, int stride) {
  RayPath path;
  path.corner_a = -d.step_row * stride;
  path.corner_b = -d.step_col;
  // march_ray itself from (0, 0), with no jumps and a visitor that stops only at the cap: the
  // cells it visits, in order. A corner step visits three cells, the second of which goes back
  // by one column from the first: (n, m-1), (n-1, m), then its state cell (n, m).
  std::vector<std::pair<int32_t, int32_t>> visits;  // (n, m) of each visited cell
  const auto cap = static_cast<size_t>(std::max(max_steps, 1)) * 3;
  march_ray(
      d, range_cells, 0, 0,
      [&](int c, int r) {
        visits.emplace_back(c * d.step_col, r * d.step_row);
        return visits.size() >= cap ? RayStep::kStop : RayStep::kContinue;
      },
      [](int, int) -> int64_t { return 0; });
  for (size_t i = 0; i < visits.size() && static_cast<int>(path.steps.size()) < max_steps;) {
    const bool corner = i + 1 < visits.size() && visits[i + 1].first < visits[i].first;
    if (corner && i + 2 >= visits.size()) break;  // cut by the cap
    const auto [n, m] = visits[corner ? i + 2 : i];
    path.steps.push_back({n * d.step_col + m * d.step_row * stride, n, m, corner ? 1 : 0});
    i += corner ? 3 : 1;
  }
  const auto count = static_cast<uint32_t>(path.steps.size());
  const int32_t max_n = path.steps.empty() ? 0 : path.steps.back().n;
  const int32_t max_m = path.steps.empty() ? 0 : path.steps.back().m;
  path.first_n.assign(static_cast<size_t>(max_n) + 2, count);
  path.first_m.assign(static_cast<size_t>(max_m) + 2, count);
  size_t vn = 0;  // n and m never decrease along the path
  size_t vm = 0;
  for (uint32_t g = 0; g < count; ++g) {
    for (; vn <= static_cast<size_t>(path.steps[g].n); ++vn) path.first_n[vn] = g;
    for (; vm <= static_cast<size_t>(path.steps[g].m); ++vm) path.first_m[vm] = g;
  }
  return path;
}

}  // namespace floorcue
