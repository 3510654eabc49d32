#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/common/pose2.hpp"
#include "core/log/atomic_stream.hpp"

namespace floorcue {

// Pose estimates in the TUM trajectory format (spec, "Estimated trajectories"): one line
// `t x y z qx qy qz qw` per estimate, space separated, z = 0 and the quaternion of the yaw
// (qx = qy = 0, qz = sin(yaw/2), qw = cos(yaw/2)). Lines starting with '#' are comments.

struct StampedPose {
  double t_s = 0.0;
  Pose2 pose;
};

// "t x y 0 0 0 qz qw" with 9 decimals for t and the quaternion, 6 for metres (micrometres).
[[nodiscard]] std::string to_tum_line(double t_s, const Pose2& pose);

// Reads a TUM file; errors name the file, the line and the field: exactly 8 finite numbers a
// line, a non-zero quaternion, timestamps that do not go backwards. A non-planar quaternion is
// read by its yaw (rotation about z). z is ignored.
[[nodiscard]] std::vector<StampedPose> read_tum(const std::filesystem::path& path);

// Streams a TUM file, put in place atomically by close().
class TumWriter {
 public:
  explicit TumWriter(const std::filesystem::path& path) : out_(path, false) {}
  void write(double t_s, const Pose2& pose) { out_.write(to_tum_line(t_s, pose) + "\n"); }
  void close() { out_.commit(); }

 private:
  AtomicStream out_;
};

}  // namespace floorcue
