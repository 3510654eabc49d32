#pragma once

#include <map>
#include <optional>
#include <string>

#include <Eigen/Geometry>

#include "core/common/pose2.hpp"
#include "core/rosbag/ros_messages.hpp"

namespace floorcue::rosbag {

// The sensor mounts of a bag's /tf_static (and /tf): each child frame's first transform from
// its parent. A static transform wins over a /tf one of the same child.
class FrameTree {
 public:
  void add(const TransformMsg& t, bool is_static);

  // `frame` in `base` (chaining through intermediate frames), or nullopt when `frame` is not
  // below `base`. Frames named alike with and without a leading '/' are the same.
  [[nodiscard]] std::optional<Eigen::Isometry3d> lookup(const std::string& base,
                                                        const std::string& frame) const;

 private:
  struct Edge {
    std::string parent;
    Eigen::Isometry3d parent_T_child;
    bool is_static = false;
  };
  std::map<std::string, Edge> parent_of_;
};

// The planar pose of a 3D sensor pose in `base`: position x, y and the yaw of the sensor's
// viewing axis (x for lidars and camera bodies; z for a REP-103 `*_optical_frame`).
[[nodiscard]] Pose2 planar_pose(const Eigen::Isometry3d& base_T_sensor, bool optical_frame = false);
[[nodiscard]] bool is_optical_frame(const std::string& frame_id);

}  // namespace floorcue::rosbag
