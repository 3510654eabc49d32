#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "core/rosbag/wire_reader.hpp"

namespace floorcue::rosbag {

struct BagTopic {
  std::string name;
  std::string type;  // normalized (ROS 1 style: "sensor_msgs/LaserScan")
  std::uint64_t message_count = 0;
};

struct BagMessage {
  const std::string& topic;
  const std::string& type;
  double bag_time_s;  // when the recorder received it (headers carry the sensor time)
  std::span<const std::uint8_t> data;
};

// A recorded bag: ROS 1 `.bag` (format 2.0, through Debian's rosbag_storage) or a ROS 2 bag
// folder (metadata.yaml + sqlite3 .db3 files). Errors are floorcue::Error naming the bag.
class BagReader {
 public:
  virtual ~BagReader() = default;
  [[nodiscard]] virtual const std::vector<BagTopic>& topics() const = 0;
  [[nodiscard]] virtual WireFormat format() const = 0;
  // Calls `fn` for every message on `topics`, in the bag's storage order.
  virtual void read(const std::set<std::string>& topics,
                    const std::function<void(const BagMessage&)>& fn) = 0;
};

// Opens a ROS 1 bag file, or a ROS 2 bag folder (or its .db3 file).
[[nodiscard]] std::unique_ptr<BagReader> open_bag(const std::filesystem::path& path);

// Whether this build reads ROS 1 bags / ROS 2 bags (FLOORCUE_ROSBAG, see core/CMakeLists.txt).
[[nodiscard]] bool ros1_bag_support_available();
[[nodiscard]] bool ros2_bag_support_available();

// The format-specific openers behind open_bag(); present only when built with support.
[[nodiscard]] std::unique_ptr<BagReader> open_ros1_bag(const std::filesystem::path& path);
[[nodiscard]] std::unique_ptr<BagReader> open_ros2_bag(const std::filesystem::path& path);

}  // namespace floorcue::rosbag
