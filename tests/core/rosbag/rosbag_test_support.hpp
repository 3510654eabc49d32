#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/rosbag/bag_import.hpp"

namespace floorcue::test {

// Stamps in the test bags are the log's t plus this (ROS stamps of 0 mean "unset").
inline constexpr double kBagEpochS = 1000.0;

// A short simulated log of maps/demo-office (floorcue simulate), made once per test binary.
[[nodiscard]] const std::filesystem::path& simulated_log();
[[nodiscard]] std::filesystem::path demo_map();

// The simulated log as a ROS 1 bag (tests/data/rosbag/log_to_ros1_bag.py, Debian's
// python3-rosbag; detections as nmcl_msgs/YoloCombinedArray) or a ROS 2 bag folder
// (log_to_ros2_bag.py, sqlite3 + CDR; detections as vision_msgs/Detection2DArray). Both store
// the messages out of time order (receive times shuffled, header stamps right). Empty when
// the bag cannot be made.
[[nodiscard]] const std::filesystem::path& ros1_bag();
[[nodiscard]] const std::filesystem::path& ros2_bag();

// The options that import those bags completely.
[[nodiscard]] rosbag::BagImportOptions ros1_import_options();
[[nodiscard]] rosbag::BagImportOptions ros2_import_options();

// Compares an import with the log it was made from, record by record (records of the same
// time in a fixed order), within what a bag stores: float32 scans, integer Yolo pixels.
void expect_same_log(const std::filesystem::path& original, const rosbag::BagImport& imported,
                     double bbox_tolerance_px);

}  // namespace floorcue::test

#define FLOORCUE_REQUIRE_ROS1_BAG()                                                                      \
  do {                                                                                                   \
    if (!::floorcue::rosbag::ros1_bag_support_available())                                               \
      GTEST_SKIP() << "this build has no ROS 1 bag support (librosbag-storage-dev not found); skipping"; \
    if (::floorcue::test::ros1_bag().empty())                                                            \
      GTEST_SKIP() << "python3 with rosbag (Debian python3-rosbag) not available; skipping";             \
  } while (0)

#define FLOORCUE_REQUIRE_ROS2_BAG()                                                        \
  do {                                                                                     \
    if (!::floorcue::rosbag::ros2_bag_support_available())                                 \
      GTEST_SKIP() << "this build has no ROS 2 bag support (sqlite3 not found); skipping"; \
    if (::floorcue::test::ros2_bag().empty()) GTEST_SKIP() << "no python3 with sqlite3";   \
  } while (0)
