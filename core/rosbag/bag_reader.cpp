#include "core/rosbag/bag_reader.hpp"

#include "core/common/error.hpp"

namespace floorcue::rosbag {

namespace fs = std::filesystem;

bool ros1_bag_support_available() {
#ifdef FLOORCUE_HAVE_ROS1_BAG
  return true;
#else
  return false;
#endif
}

bool ros2_bag_support_available() {
#ifdef FLOORCUE_HAVE_ROS2_BAG
  return true;
#else
  return false;
#endif
}

namespace {

[[noreturn]] void no_support(const fs::path& path, const char* what, const char* packages) {
  throw Error(std::string("this floorcue was built without ") + what + " support (FLOORCUE_ROSBAG: install " +
                  packages + " and rebuild)",
              {path.string()});
}

bool is_ros2_bag(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return true;
  return path.extension() == ".db3" || path.filename() == "metadata.yaml";
}

}  // namespace

std::unique_ptr<BagReader> open_bag(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw Error("no such bag file or folder", {path.string()});
  if (is_ros2_bag(path)) {
    if (!ros2_bag_support_available()) no_support(path, "ROS 2 bag", "libsqlite3-dev");
    return open_ros2_bag(path);
  }
  if (!ros1_bag_support_available())
    no_support(path, "ROS 1 bag", "librosbag-storage-dev libsensor-msgs-dev libnav-msgs-dev");
  return open_ros1_bag(path);
}

#ifndef FLOORCUE_HAVE_ROS1_BAG
std::unique_ptr<BagReader> open_ros1_bag(const fs::path& path) {
  no_support(path, "ROS 1 bag", "librosbag-storage-dev");
}
#endif
#ifndef FLOORCUE_HAVE_ROS2_BAG
std::unique_ptr<BagReader> open_ros2_bag(const fs::path& path) {
  no_support(path, "ROS 2 bag", "libsqlite3-dev");
}
#endif

}  // namespace floorcue::rosbag
