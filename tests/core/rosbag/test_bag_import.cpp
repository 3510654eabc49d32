#include <gtest/gtest.h>
#include <algorithm>

#include <gmock/gmock.h>

#include "core/common/error.hpp"
#include "core/rosbag/bag_import.hpp"
#include "core/sim/sensor_rig.hpp"
#include "tests/core/rosbag/rosbag_test_support.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

using test::ros1_bag;
using test::ros2_bag;
using ::testing::HasSubstr;

rosbag::BagImport import(const std::filesystem::path& bag, const rosbag::BagImportOptions& options) {
  std::unique_ptr<rosbag::BagReader> reader = rosbag::open_bag(bag);
  return rosbag::import_bag(*reader, bag.string(), options);
}

std::string import_error(const std::filesystem::path& bag, const rosbag::BagImportOptions& options) {
  try {
    (void)import(bag, options);
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

bool sorted_by_time(const std::vector<LogRecord>& records) {
  return std::is_sorted(records.begin(), records.end(), [](const LogRecord& a, const LogRecord& b) {
    return record_time_s(a) < record_time_s(b);
  });
}

// The test bags store their messages out of time order: each round trip also checks that the
// import is sorted by the header stamps.
TEST(RosbagImport, Ros1BagStoredOutOfOrderRoundTripsRecordByRecordSorted) {
  FLOORCUE_REQUIRE_ROS1_BAG();
  const rosbag::BagImport imported = import(ros1_bag(), test::ros1_import_options());
  EXPECT_TRUE(imported.warnings.empty());
  EXPECT_TRUE(sorted_by_time(imported.records));
  test::expect_same_log(test::simulated_log(), imported, 0.5);  // nmcl_msgs/Yolo has integer pixels
}

TEST(RosbagImport, Ros2BagStoredOutOfOrderRoundTripsRecordByRecordSorted) {
  FLOORCUE_REQUIRE_ROS2_BAG();
  const rosbag::BagImport imported = import(ros2_bag(), test::ros2_import_options());
  EXPECT_TRUE(sorted_by_time(imported.records));
  test::expect_same_log(test::simulated_log(), imported, 1e-9);
}

TEST(RosbagImport, BadTopicsAreClearErrors) {
  FLOORCUE_REQUIRE_ROS2_BAG();
  rosbag::BagImportOptions o = test::ros2_import_options();
  o.odom_topic = "/foo";
  const std::string e = import_error(ros2_bag(), o);
  EXPECT_THAT(e, HasSubstr("topic /foo not in the bag; topics are: "));
  EXPECT_THAT(e, HasSubstr("/odom (nav_msgs/Odometry)"));
  o = test::ros2_import_options();
  o.scans = {{"/cam0/camera_info", ""}};
  EXPECT_THAT(
      import_error(ros2_bag(), o),
      HasSubstr("topic /cam0/camera_info has type sensor_msgs/CameraInfo, which floorcue cannot import "
                "as scans"));
  o.scans.clear();
  EXPECT_THAT(import_error(ros2_bag(), o), HasSubstr("no --scan topic"));
}

TEST(RosbagImport, SensorWithoutMountIsAnErrorUnlessTheRigGivesIt) {
  FLOORCUE_REQUIRE_ROS2_BAG();
  rosbag::BagImportOptions o = test::ros2_import_options();
  o.base_frame = "robot";
  EXPECT_THAT(import_error(ros2_bag(), o),
              HasSubstr("sensor front_laser: no transform from robot to its frame \"front_laser\""));
  const sim::SensorRig rig = sim::youbot_rig();  // same sensor ids as the simulated log
  o.rig_lidars = rig.lidars;
  o.rig_cameras = rig.cameras;
  const rosbag::BagImport imported = import(ros2_bag(), o);
  EXPECT_EQ(imported.header.lidars[1].pose, rig.lidars[1].pose);
  EXPECT_EQ(imported.header.cameras[3], rig.cameras[3]);
  // --list: topics, normalized types and counts
  const std::unique_ptr<rosbag::BagReader> bag = rosbag::open_bag(ros2_bag());
  const auto scan = std::find_if(bag->topics().begin(), bag->topics().end(),
                                 [](const rosbag::BagTopic& t) { return t.name == "/scan_front_laser"; });
  ASSERT_NE(scan, bag->topics().end());
  EXPECT_EQ(scan->type, "sensor_msgs/LaserScan");  // from sensor_msgs/msg/LaserScan
  EXPECT_GT(scan->message_count, 10u);
}

TEST(RosbagImport, ClassIndicesWithoutClassNamesAreNumbersWithAWarning) {
  FLOORCUE_REQUIRE_ROS1_BAG();
  rosbag::BagImportOptions o = test::ros1_import_options();
  o.class_names.clear();
  const rosbag::BagImport imported = import(ros1_bag(), o);
  const auto with_objects =
      std::find_if(imported.records.begin(), imported.records.end(), [](const LogRecord& r) {
        return std::holds_alternative<DetectionsRecord>(r) && !std::get<DetectionsRecord>(r).objects.empty();
      });
  ASSERT_NE(with_objects, imported.records.end());
  EXPECT_EQ(std::get<DetectionsRecord>(*with_objects).objects[0].class_name.find_first_not_of("0123456789"),
            std::string::npos);
  ASSERT_EQ(imported.warnings.size(), 1u);
  EXPECT_THAT(imported.warnings[0], HasSubstr("no --classes"));
}

TEST(BagReader, AbsentAndCorruptBagsAreErrors) {
  test::TempDir dir;
  EXPECT_THROW((void)rosbag::open_bag(dir / "absent.bag"), Error);
  test::write_text(dir / "garbage.bag", "#ROSBAG V2.0\nthis is not a bag");
  if (rosbag::ros1_bag_support_available()) {
    EXPECT_THROW((void)rosbag::open_bag(dir / "garbage.bag"), Error);
  }
  std::filesystem::create_directories(dir / "ros2");
  test::write_text(dir / "ros2" / "x.db3", "not sqlite");
  if (rosbag::ros2_bag_support_available()) {
    EXPECT_THROW((void)rosbag::open_bag(dir / "ros2"), Error);
  }
}

// metadata.yaml names the bag's .db3 files relative to its folder; one that names a file outside
// it (up with "..", or absolute) is refused, not read, even when that file is a bag (issue 23).
TEST(BagReader, Ros2MetadataNamesOnlyFilesInsideTheBag) {
  FLOORCUE_REQUIRE_ROS2_BAG();
  test::TempDir dir;
  std::filesystem::path db3;
  for (const auto& e : std::filesystem::directory_iterator(test::ros2_bag()))
    if (e.path().extension() == ".db3") db3 = e.path();
  ASSERT_FALSE(db3.empty());
  std::filesystem::copy_file(db3, dir / "elsewhere.db3");
  std::filesystem::create_directories(dir / "bag");
  for (const std::string& name : {std::string("../elsewhere.db3"), (dir / "elsewhere.db3").string()}) {
    test::write_text(dir / "bag" / "metadata.yaml",
                     "rosbag2_bagfile_information:\n  storage_identifier: sqlite3\n  relative_file_paths:\n"
                     "    - " +
                         name + "\n");
    try {
      (void)rosbag::open_bag(dir / "bag");
      ADD_FAILURE() << "opened the bag " << name << " names";
    } catch (const Error& e) {
      EXPECT_THAT(e.what(), HasSubstr("relative_file_paths names " + name +
                                      ", which is not a file inside the bag's folder"));
    }
  }
  std::filesystem::copy_file(db3, dir / "bag" / "inside.db3");
  test::write_text(dir / "bag" / "metadata.yaml",
                   "rosbag2_bagfile_information:\n  relative_file_paths:\n    - ./inside.db3\n");
  EXPECT_FALSE(rosbag::open_bag(dir / "bag")->topics().empty());
}

}  // namespace
}  // namespace floorcue
