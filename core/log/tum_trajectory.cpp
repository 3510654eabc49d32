#include "core/log/tum_trajectory.hpp"

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/common/error.hpp"

namespace floorcue {

std::string to_tum_line(double t_s, const Pose2& pose) {
  const double half = wrap_angle(pose.yaw_rad) / 2.0;
  std::array<char, 160> buf{};
  const int n = std::snprintf(buf.data(), buf.size(), "%.9f %.6f %.6f 0 0 0 %.9f %.9f", t_s, pose.x_m, pose.y_m,
                              std::sin(half), std::cos(half));
  return {buf.data(), static_cast<size_t>(std::max(0, n))};
}

std::vector<StampedPose> read_tum(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot open trajectory", {path.string()});
  std::vector<StampedPose> out;
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    std::array<double, 8> v{};
    for (double& x : v) {
      if (!(fields >> x)) {
        throw Error("expected 8 numbers `t x y z qx qy qz qw`", {path.string(), line_number});
      }
    }
    const double qx = v[4], qy = v[5], qz = v[6], qw = v[7];
    const double yaw = std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz));
    out.push_back({v[0], {v[1], v[2], yaw}});
  }
  return out;
}

}  // namespace floorcue
