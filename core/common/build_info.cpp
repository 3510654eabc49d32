#include "core/common/build_info.hpp"

#include "core/cad/cad_reader.hpp"
#include "core/rosbag/bag_reader.hpp"

namespace floorcue {

BuildInfo build_info() {
  BuildInfo b;
  b.version = detail::kBuildVersion;
  b.commit = detail::kBuildCommit;
  b.cad_import = cad_support_available();
  b.ros1_bags = rosbag::ros1_bag_support_available();
  b.ros2_bags = rosbag::ros2_bag_support_available();
  return b;
}

std::string version_text(const BuildInfo& b) {
  auto yes_no = [](bool v) { return v ? "yes" : "no"; };
  std::string out = "floorcue " + std::string(b.version) + "\ncommit " + std::string(b.commit) + "\n";
  out += std::string("GDAL (CAD drawings): ") + yes_no(b.cad_import) + "\n";
  out += std::string("ROS 1 bags: ") + yes_no(b.ros1_bags) + "\n";
  out += std::string("ROS 2 bags: ") + yes_no(b.ros2_bags);
  return out;
}

}  // namespace floorcue
