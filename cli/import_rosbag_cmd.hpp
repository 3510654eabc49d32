#pragma once

#include <CLI/CLI.hpp>

#include "cli/commands.hpp"

namespace floorcue::cli {

// `floorcue import rosbag`: a ROS 1 or ROS 2 bag to a sensor log (core/rosbag/); added under
// `floorcue import` by cli/import_cmd.cpp.
void register_import_rosbag(CLI::App& import, Runner& run);

}  // namespace floorcue::cli
