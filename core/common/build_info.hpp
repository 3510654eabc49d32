#pragma once

#include <string>
#include <string_view>

namespace floorcue {

// What this build of floorcue is (`floorcue --version`).
struct BuildInfo {
  std::string_view version;  // the project version, "0.1.0"
  // The git commit of the last CMake configure ("a92a506c1d2e", "...-dirty" with uncommitted
  // changes), "unknown" when built outside a git checkout (cmake/FloorcueGitCommit.cmake).
  std::string_view commit;
  bool cad_import = false;  // GDAL: DXF, DWG and SVG drawings (core/cad)
  bool ros1_bags = false;   // ROS 1 .bag files (core/rosbag/ros1)
  bool ros2_bags = false;   // ROS 2 bag folders, sqlite3 (core/rosbag/ros2)
};

[[nodiscard]] BuildInfo build_info();

// The text of `floorcue --version`: "floorcue 0.1.0", "commit ...", then one line per optional part.
[[nodiscard]] std::string version_text(const BuildInfo& info = build_info());

namespace detail {
extern const char* const kBuildVersion;  // defined in the generated build_version.cpp
extern const char* const kBuildCommit;
}  // namespace detail

}  // namespace floorcue
