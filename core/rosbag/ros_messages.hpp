#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/rosbag/wire_reader.hpp"

namespace floorcue::rosbag {

// The fields of the ROS messages the importer reads, decoded from ROS 1 or CDR bytes. Type
// names are ROS 1 style ("sensor_msgs/LaserScan"); ROS 2's "pkg/msg/Type" is normalized first.

struct Stamped {
  double t_s = 0.0;  // header stamp, seconds
  std::string frame_id;
};

struct LaserScanMsg {
  Stamped header;
  double angle_min_rad = 0.0;
  double angle_max_rad = 0.0;
  double angle_increment_rad = 0.0;
  double range_min_m = 0.0;
  double range_max_m = 0.0;
  std::vector<double> ranges_m;
};

// nav_msgs/Odometry, geometry_msgs/PoseStamped, geometry_msgs/PoseWithCovarianceStamped.
struct PoseMsg {
  Stamped header;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

// One transform of a tf2_msgs/TFMessage: `child` in `header.frame_id`.
struct TransformMsg {
  Stamped header;
  std::string child_frame_id;
  Eigen::Isometry3d parent_T_child = Eigen::Isometry3d::Identity();
};

struct CameraInfoMsg {
  Stamped header;
  int width_px = 0;
  int height_px = 0;
  std::array<double, 9> k{};  // row-major intrinsics
};

// A detector's boxes for one image. `class_key` is the class name, or its index in the map's
// class list when `class_is_index` (vision_msgs ROS 1 ids, nmcl_msgs semclass).
struct BoxMsg {
  std::string class_key;
  bool class_is_index = false;
  double score = 0.0;
  std::array<double, 4> bbox_px{};  // u_min, v_min, u_max, v_max
};
struct ImageDetectionsMsg {
  Stamped header;
  int camera_index = -1;  // nmcl_msgs camID; -1 when the message does not say
  std::vector<BoxMsg> boxes;
};

// The types import reads; other types are listed by --list but refused as an input.
[[nodiscard]] bool is_scan_type(const std::string& type);
[[nodiscard]] bool is_pose_type(const std::string& type);
[[nodiscard]] bool is_detections_type(const std::string& type);
inline constexpr const char* kTfType = "tf2_msgs/TFMessage";
inline constexpr const char* kCameraInfoType = "sensor_msgs/CameraInfo";
// "sensor_msgs/msg/LaserScan" -> "sensor_msgs/LaserScan"; ROS 1 names are returned as they are.
[[nodiscard]] std::string normalize_type(const std::string& type);

[[nodiscard]] LaserScanMsg decode_laser_scan(WireReader& in);
[[nodiscard]] PoseMsg decode_pose(WireReader& in, const std::string& type);
[[nodiscard]] std::vector<TransformMsg> decode_tf(WireReader& in);
[[nodiscard]] CameraInfoMsg decode_camera_info(WireReader& in);
// vision_msgs/Detection2DArray gives one image, nmcl_msgs/YoloCombinedArray one per camera.
[[nodiscard]] std::vector<ImageDetectionsMsg> decode_detections(WireReader& in, const std::string& type);

}  // namespace floorcue::rosbag
