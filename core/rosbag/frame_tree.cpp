#include "core/rosbag/frame_tree.hpp"

#include <cmath>

namespace floorcue::rosbag {

namespace {

std::string key(const std::string& frame) {
  return !frame.empty() && frame[0] == '/' ? frame.substr(1) : frame;
}

}  // namespace

void FrameTree::add(const TransformMsg& t, bool is_static) {
  const std::string child = key(t.child_frame_id);
  const auto it = parent_of_.find(child);
  if (it != parent_of_.end() && (it->second.is_static || !is_static)) return;  // keep the first, static first
  parent_of_[child] = Edge{key(t.header.frame_id), t.parent_T_child, is_static};
}

std::optional<Eigen::Isometry3d> FrameTree::lookup(const std::string& base, const std::string& frame) const {
  const std::string target = key(base);
  std::string at = key(frame);
  Eigen::Isometry3d base_T_frame = Eigen::Isometry3d::Identity();
  for (std::size_t steps = 0; steps <= parent_of_.size(); ++steps) {  // a cycle ends the walk
    if (at == target) return base_T_frame;
    const auto it = parent_of_.find(at);
    if (it == parent_of_.end()) return std::nullopt;
    base_T_frame = it->second.parent_T_child * base_T_frame;
    at = it->second.parent;
  }
  return std::nullopt;
}

bool is_optical_frame(const std::string& frame_id) {
  constexpr std::string_view kSuffix = "optical_frame";
  return frame_id.size() >= kSuffix.size() && frame_id.ends_with(kSuffix);
}

Pose2 planar_pose(const Eigen::Isometry3d& base_T_sensor, bool optical_frame) {
  const Eigen::Vector3d axis =
      base_T_sensor.linear() * (optical_frame ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX());
  const Eigen::Vector3d& p = base_T_sensor.translation();
  return {p.x(), p.y(), std::atan2(axis.y(), axis.x())};
}

}  // namespace floorcue::rosbag
