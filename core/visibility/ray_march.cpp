#include "core/visibility/ray_march.hpp"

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

}  // namespace floorcue
