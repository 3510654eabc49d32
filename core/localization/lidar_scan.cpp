#include "core/localization/lidar_scan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace floorcue {

void append_beam_ends(const LidarInfo& lidar, const ScanRecord& scan, BeamEnds& out, bool drop_max_range) {
  const double c0 = std::cos(lidar.pose.yaw_rad);
  const double s0 = std::sin(lidar.pose.yaw_rad);
  for (size_t i = 0; i < scan.ranges_m.size(); ++i) {
    const double r = scan.ranges_m[i];
    if (!lidar.valid_range(r) || (drop_max_range && r >= lidar.range_max_m)) continue;
    const double a = lidar.beam_angle_rad(static_cast<int>(i));
    const double sx = r * std::cos(a);  // in the sensor frame
    const double sy = r * std::sin(a);
    out.push_back(lidar.pose.x_m + c0 * sx - s0 * sy, lidar.pose.y_m + s0 * sx + c0 * sy);
  }
}

ScanAssembler::ScanAssembler(const LogHeader& header, bool drop_max_range)
    : lidars_(header.lidars), drop_max_range_(drop_max_range), pending_(header.lidars.size()) {}

MergedScan ScanAssembler::take_pending() {
  MergedScan merged;
  merged.t_s = -std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < pending_.size(); ++k) {
    if (!pending_[k]) continue;
    merged.t_s = std::max(merged.t_s, pending_[k]->t_s);
    append_beam_ends(lidars_[k], *pending_[k], merged.ends, drop_max_range_);
    pending_[k].reset();
  }
  pending_count_ = 0;
  return merged;
}

std::vector<MergedScan> ScanAssembler::add(const ScanRecord& scan) {
  std::vector<MergedScan> out;
  const auto k = static_cast<size_t>(scan.lidar);
  if (k >= pending_.size()) return out;
  if (pending_[k]) out.push_back(take_pending());
  pending_[k] = scan;
  ++pending_count_;
  if (pending_count_ == pending_.size()) out.push_back(take_pending());
  return out;
}

BeamEnds mask_beams(const BeamEnds& ends, const std::vector<DetectionCone>& cones) {
  if (cones.empty()) return ends;
  BeamEnds out;
  for (size_t i = 0; i < ends.size(); ++i) {
    const Point2 p(ends.x_m[i], ends.y_m[i]);
    const bool masked = std::any_of(cones.begin(), cones.end(), [&](const DetectionCone& c) { return c.contains(p); });
    if (!masked) out.push_back(ends.x_m[i], ends.y_m[i]);
  }
  return out;
}

BeamEnds subsample_beams(const BeamEnds& ends, size_t max_beams) {
  const size_t n = ends.size();
  if (n <= max_beams) return ends;
  BeamEnds out;
  out.x_m.reserve(max_beams);
  out.y_m.reserve(max_beams);
  for (size_t i = 0; i < max_beams; ++i) {
    const size_t j = i * n / max_beams;
    out.x_m.push_back(ends.x_m[j]);
    out.y_m.push_back(ends.y_m[j]);
  }
  return out;
}

}  // namespace floorcue
