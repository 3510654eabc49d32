// floorcue import rosbag: a sensor log (log v1) from a ROS 1 bag or a ROS 2 bag folder.

#include "cli/import_rosbag_cmd.hpp"

#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "cli/map_input.hpp"
#include "core/common/error.hpp"
#include "core/log/log_writer.hpp"
#include "core/rosbag/bag_import.hpp"
#include "core/sim/sensor_rig.hpp"

namespace floorcue::cli {

namespace {

struct RosbagOptions {
  std::string bag;
  std::string output;
  bool list = false;
  std::vector<std::string> scans;
  std::string odom;
  std::vector<std::string> detections;
  std::string ground_truth;
  std::string rig;
  std::string base_frame = "base_link";
  std::string classes;
};

int list_topics(rosbag::BagReader& bag) {
  std::cout << std::left << std::setw(32) << "topic" << std::setw(40) << "type"
            << "messages\n";
  for (const rosbag::BagTopic& t : bag.topics())
    std::cout << std::left << std::setw(32) << t.name << std::setw(40) << t.type << t.message_count << "\n";
  return kExitOk;
}

// --classes: a map (its class list, in order) or names separated by commas.
std::vector<std::string> class_names(const std::string& arg) {
  std::vector<std::string> names;
  if (arg.empty()) return names;
  if (std::filesystem::exists(arg)) {
    for (const ObjectClass& c : load_map_input(arg, false).map.classes) names.push_back(c.name);
    return names;
  }
  std::istringstream in(arg);
  for (std::string name; std::getline(in, name, ',');) names.push_back(name);
  return names;
}

int run_import_rosbag(const RosbagOptions& o) {
  std::unique_ptr<rosbag::BagReader> bag = rosbag::open_bag(o.bag);
  if (o.list) return list_topics(*bag);
  if (o.output.empty()) throw Error("import rosbag needs -o LOG (or --list)");
  rosbag::BagImportOptions options;
  for (const std::string& s : o.scans) options.scans.push_back(rosbag::parse_topic_spec(s));
  for (const std::string& d : o.detections) options.detections.push_back(rosbag::parse_topic_spec(d));
  options.odom_topic = o.odom;
  options.ground_truth_topic = o.ground_truth;
  options.base_frame = o.base_frame;
  options.class_names = class_names(o.classes);
  options.notes = "imported from " + std::filesystem::path(o.bag).filename().string();
  if (!o.rig.empty()) {
    const sim::SensorRig rig = sim::load_sensor_rig(o.rig);
    options.rig_lidars = rig.lidars;
    options.rig_cameras = rig.cameras;
  }
  const rosbag::BagImport imported = rosbag::import_bag(*bag, o.bag, options);
  for (const std::string& w : imported.warnings) std::cerr << "warning: " << w << "\n";
  LogWriter writer(o.output, imported.header);
  std::size_t counts[std::variant_size_v<LogRecord>] = {};
  for (const LogRecord& r : imported.records) {
    writer.write(r);
    ++counts[r.index()];
  }
  writer.close();
  std::printf("log:     %s (%zu records)\n", o.output.c_str(), imported.records.size());
  std::printf("records: %zu odom, %zu scans, %zu detections, %zu ground truth\n", counts[0], counts[1],
              counts[2], counts[3]);
  std::printf("sensors: %zu lidars, %zu cameras\n", imported.header.lidars.size(),
              imported.header.cameras.size());
  return kExitOk;
}

}  // namespace

void register_import_rosbag(CLI::App& import, Runner& run) {
  auto o = std::make_shared<RosbagOptions>();
  CLI::App* sub = import.add_subcommand(
      "rosbag",
      "Import a ROS 1 bag (.bag) or a ROS 2 bag folder (sqlite3) as a sensor log: LaserScan, Odometry, "
      "Detection2DArray or nmcl_msgs/YoloCombinedArray, PoseStamped ground truth; mounts from /tf_static");
  sub->add_option("bag", o->bag, "The ROS 1 .bag file, or the ROS 2 bag folder (metadata.yaml + .db3)")
      ->required();
  sub->add_option("-o,--output", o->output, "The log to write (.jsonl, or .jsonl.gz for gzip)");
  sub->add_flag("--list", o->list, "Print the bag's topics, types and message counts, then exit");
  sub->add_option("--scan", o->scans, "TOPIC[:LIDAR_ID]: a sensor_msgs/LaserScan topic (repeatable)");
  sub->add_option("--odom", o->odom, "The nav_msgs/Odometry topic");
  sub->add_option("--detections", o->detections,
                  "TOPIC[:CAMERA_ID]: a vision_msgs/Detection2DArray or nmcl_msgs/YoloCombinedArray topic "
                  "(repeatable; YoloCombinedArray cameras are cam<camID>)");
  sub->add_option("--ground-truth", o->ground_truth,
                  "A geometry_msgs/PoseStamped, PoseWithCovarianceStamped or nav_msgs/Odometry topic");
  sub->add_option("--rig", o->rig,
                  "Sensor rig (schemas/sensor-rig.schema.json): sensors of the same id take their mount and "
                  "intrinsics from it instead of /tf_static and CameraInfo");
  sub->add_option("--base-frame", o->base_frame, "The robot's base frame in /tf_static (default base_link)");
  sub->add_option("--classes", o->classes,
                  "MAP or NAME,NAME,...: the class names for detectors that send class indices");
  sub->callback([o, &run] { run = [o] { return run_import_rosbag(*o); }; });
}

}  // namespace floorcue::cli
