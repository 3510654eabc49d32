// floorcue --version: the version, the git commit and the optional parts compiled in.
#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "core/cad/cad_reader.hpp"
#include "core/rosbag/bag_reader.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue {
namespace {

TEST(VersionCmd, PrintsVersionCommitAndOptionalParts) {
  const auto r = test::run_floorcue("--version");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 5U) << r.out;
  EXPECT_EQ(lines[0], "floorcue " FLOORCUE_TEST_PROJECT_VERSION);
  EXPECT_TRUE(std::regex_match(lines[1], std::regex("commit ([0-9a-f]{7,40}(-dirty)?|unknown)"))) << lines[1];
  if (std::filesystem::exists(test::source_dir() / ".git")) {
    EXPECT_NE(lines[1], "commit unknown");
  }
  auto yes_no = [](bool v) { return std::string(v ? "yes" : "no"); };
  EXPECT_EQ(lines[2], "GDAL (CAD drawings): " + yes_no(cad_support_available()));
  EXPECT_EQ(lines[3], "ROS 1 bags: " + yes_no(rosbag::ros1_bag_support_available()));
  EXPECT_EQ(lines[4], "ROS 2 bags: " + yes_no(rosbag::ros2_bag_support_available()));
}

}  // namespace
}  // namespace floorcue
