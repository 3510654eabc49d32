#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/log/log_records.hpp"
#include "core/rosbag/bag_reader.hpp"

namespace floorcue::rosbag {

// A topic to import and the header sensor id it becomes ("TOPIC[:ID]" on the command line).
struct TopicSpec {
  std::string topic;
  std::string sensor_id;  // "" = derived: the topic without its leading '/', '/' -> '_'
};
[[nodiscard]] TopicSpec parse_topic_spec(const std::string& text);

// What `floorcue import rosbag` reads from a bag (docs in README "Logs from ROS bags").
struct BagImportOptions {
  std::vector<TopicSpec> scans;          // sensor_msgs/LaserScan, one lidar each
  std::string odom_topic;                // nav_msgs/Odometry
  std::vector<TopicSpec> detections;     // vision_msgs/Detection2DArray, nmcl_msgs/YoloCombinedArray
  std::string ground_truth_topic;        // optional: PoseStamped, PoseWithCovarianceStamped, Odometry
  // Mounts (and intrinsics) that override the bag's: sensors of the same id take them from here
  // (`--rig`: the lidars and cameras of a sensor-rig file).
  std::vector<LidarInfo> rig_lidars;
  std::vector<CameraInfo> rig_cameras;
  std::string base_frame = "base_link";  // the frame the sensor mounts are expressed in
  std::vector<std::string> class_names;  // class index -> name, for detectors that send indices
  std::string robot;                     // header free text
  std::string notes;
};

struct BagImport {
  LogHeader header;
  std::vector<LogRecord> records;  // sorted by time
  std::vector<std::string> warnings;
};

// Reads the options' topics and the mounts (/tf_static, /tf) and intrinsics
// (sensor_msgs/CameraInfo topics) from `bag`, and returns the log, records sorted by the
// header stamps. Errors (floorcue::Error naming `bag_name`): a topic not in the bag (listing
// those there), a type floorcue does not read, a topic without messages, a corrupt message,
// a sensor whose mount or intrinsics are nowhere.
[[nodiscard]] BagImport import_bag(BagReader& bag, const std::string& bag_name,
                                   const BagImportOptions& options);

}  // namespace floorcue::rosbag
