#include "core/log/tum_trajectory.hpp"

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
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

namespace {

constexpr std::array<const char*, 8> kTumFields{"t", "x", "y", "z", "qx", "qy", "qz", "qw"};

// The 8 numbers of a TUM line; errors name the line and the field (1-based, and by name).
std::array<double, 8> tum_numbers(const std::string& line, const std::string& file, int line_number) {
  std::istringstream words(line);
  std::array<double, 8> v{};
  std::string word;
  size_t n = 0;
  while (words >> word) {
    if (n == v.size()) {
      throw Error("more than 8 fields: expected `t x y z qx qy qz qw` separated by spaces",
                  {file, line_number});
    }
    const std::string field = std::string("field ") + std::to_string(n + 1) + " (" + kTumFields[n] + ")";
    char* end = nullptr;
    errno = 0;
    v[n] = std::strtod(word.c_str(), &end);
    if (end == word.c_str() || *end != '\0') {
      throw Error(field + ": expected a number, got \"" + word + "\"", {file, line_number});
    }
    if (errno == ERANGE || !std::isfinite(v[n])) {
      throw Error(field + ": expected a finite number, got \"" + word + "\"", {file, line_number});
    }
    ++n;
  }
  if (n < v.size()) {
    throw Error(std::to_string(n) + " of 8 fields: expected `t x y z qx qy qz qw` separated by spaces",
                {file, line_number});
  }
  return v;
}

}  // namespace

std::vector<StampedPose> read_tum(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error("is a folder, expected a trajectory file", {file});
  std::ifstream in(path);
  if (!in) throw Error("cannot open trajectory", {file});
  std::vector<StampedPose> out;
  std::string line;
  int line_number = 0;
  int last_line = 0;
  while (std::getline(in, line)) {
    ++line_number;
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::array<double, 8> v = tum_numbers(line, file, line_number);
    const double qx = v[4], qy = v[5], qz = v[6], qw = v[7];
    if (qx == 0.0 && qy == 0.0 && qz == 0.0 && qw == 0.0) {
      throw Error("the quaternion qx qy qz qw is 0 0 0 0, not a rotation", {file, line_number});
    }
    if (!out.empty() && v[0] < out.back().t_s) {
      throw Error("timestamps go backwards: t = " + std::to_string(v[0]) + " after t = " +
                      std::to_string(out.back().t_s) + " on line " + std::to_string(last_line),
                  {file, line_number});
    }
    const double yaw = std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz));
    out.push_back({v[0], {v[1], v[2], yaw}});
    last_line = line_number;
  }
  return out;
}

}  // namespace floorcue
