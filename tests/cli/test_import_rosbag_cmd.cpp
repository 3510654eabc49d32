#include <gtest/gtest.h>

#include <gmock/gmock.h>

#include "core/log/log_reader.hpp"
#include "core/rosbag/bag_reader.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue::test {
namespace {

using ::testing::HasSubstr;

// `floorcue import rosbag` on a ROS 2 bag that tests/data/rosbag/log_to_ros2_bag.py makes
// from a simulated log (the ROS 1 and record-by-record tests are in tests/core/rosbag/).
TEST(ImportRosbagCmd, ListsTopicsThenImportsALogTheReaderAccepts) {
  if (!rosbag::ros2_bag_support_available()) GTEST_SKIP() << "this build has no ROS 2 bag support; skipping";
  const std::string& python = python_with_module("sqlite3");
  if (python.empty()) GTEST_SKIP() << "no python3 with sqlite3; skipping";
  TempDir dir;
  const auto map = source_dir() / "maps" / "demo-office" / "demo-office.floorcue.json";
  ASSERT_EQ(run_floorcue("simulate " + shell_quote(map) + " -o " + shell_quote(dir / "sim.jsonl") +
                         " --duration 2 -q")
                .exit_code,
            0);
  const std::string convert = shell_quote(python) + " " +
                              shell_quote(test_data_dir() / "rosbag" / "log_to_ros2_bag.py") + " " +
                              shell_quote(dir / "sim.jsonl") + " " + shell_quote(dir / "bag");
  ASSERT_EQ(std::system(convert.c_str()), 0) << convert;

  const CommandResult list = run_floorcue("import rosbag " + shell_quote(dir / "bag") + " --list");
  EXPECT_EQ(list.exit_code, 0) << list.err;
  EXPECT_THAT(list.out, HasSubstr("/odom"));
  EXPECT_THAT(list.out, HasSubstr("nav_msgs/Odometry"));
  EXPECT_THAT(list.out, HasSubstr("vision_msgs/Detection2DArray"));

  const std::string topics =
      " --scan /scan_front_laser:front_laser --scan /scan_rear_laser:rear_laser --odom /odom"
      " --ground-truth /ground_truth --detections /cam0/detections";
  const CommandResult r = run_floorcue("import rosbag " + shell_quote(dir / "bag") + " -o " +
                                       shell_quote(dir / "out.jsonl.gz") + topics);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("sensors: 2 lidars, 1 cameras"));
  LogReader reader(dir / "out.jsonl.gz");
  EXPECT_EQ(reader.header().lidars.size(), 2u);
  int records = 0;
  while (reader.next()) ++records;
  EXPECT_GT(records, 50);

  const CommandResult bad = run_floorcue("import rosbag " + shell_quote(dir / "bag") + " -o " +
                                         shell_quote(dir / "x.jsonl") + " --scan /nope --odom /odom");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("topic /nope not in the bag; topics are: "));
  EXPECT_FALSE(std::filesystem::exists(dir / "x.jsonl"));
}

}  // namespace
}  // namespace floorcue::test
