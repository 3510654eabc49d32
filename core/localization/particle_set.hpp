#pragma once

#include <cstddef>
#include <vector>

#include "core/common/pose2.hpp"

namespace floorcue {

// The particles of the filter (paper Sec. III-A: state (x, y, theta) and weight), stored as
// structure of arrays so that the sensor models' loops vectorise. Weights are normalised
// (sum 1) between filter steps.
struct ParticleSet {
  std::vector<double> x_m;
  std::vector<double> y_m;
  std::vector<double> yaw_rad;
  std::vector<double> weight;

  [[nodiscard]] size_t size() const { return x_m.size(); }
  [[nodiscard]] bool empty() const { return x_m.empty(); }
  void resize(size_t n) {
    x_m.resize(n);
    y_m.resize(n);
    yaw_rad.resize(n);
    weight.resize(n, n == 0 ? 0.0 : 1.0 / static_cast<double>(n));
  }
  [[nodiscard]] Pose2 pose(size_t i) const { return {x_m[i], y_m[i], yaw_rad[i]}; }
  void set_pose(size_t i, const Pose2& p) {
    x_m[i] = p.x_m;
    y_m[i] = p.y_m;
    yaw_rad[i] = p.yaw_rad;
  }
  void set_uniform_weights() {
    const double w = empty() ? 0.0 : 1.0 / static_cast<double>(size());
    for (double& v : weight) v = w;
  }
};

}  // namespace floorcue
