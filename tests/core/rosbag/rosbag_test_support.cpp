#include "tests/core/rosbag/rosbag_test_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <tuple>

#include "core/log/log_reader.hpp"
#include "core/map/native_format.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue::test {

namespace {

TempDir& work_dir() {
  static TempDir dir;  // lives until the test binary exits
  return dir;
}

std::string demo_class_list() {
  std::string names;
  for (const ObjectClass& c : load_semantic_map(demo_map()).classes)
    names += (names.empty() ? "" : ",") + c.name;
  return names;
}

// Runs a converter script; returns `out`, or "" (with the command on stderr) when it failed.
std::filesystem::path convert(const std::string& python, const std::string& script, const std::string& out,
                              const std::string& extra) {
  if (python.empty() || simulated_log().empty()) return {};
  const std::filesystem::path path = work_dir() / out;
  const std::string cmd = shell_quote(python) + " " + shell_quote(test_data_dir() / "rosbag" / script) + " " +
                          shell_quote(simulated_log()) + " " + shell_quote(path) + " " + extra;
  if (std::system(cmd.c_str()) != 0) {
    std::cerr << "bag conversion failed: " << cmd << "\n";
    return {};
  }
  return path;
}

std::vector<rosbag::TopicSpec> scan_topics() {
  return {{"/scan_front_laser", "front_laser"}, {"/scan_rear_laser", "rear_laser"}};
}

// Records of the same time sorted by type, then sensor: the order both sides agree on.
std::vector<LogRecord> canonical(std::vector<LogRecord> records) {
  auto key = [](const LogRecord& r) {
    int sensor = 0;
    if (const auto* s = std::get_if<ScanRecord>(&r)) sensor = s->lidar;
    if (const auto* d = std::get_if<DetectionsRecord>(&r)) sensor = d->camera;
    return std::make_tuple(std::round(record_time_s(r) * 1e6), r.index(), sensor);
  };
  std::stable_sort(records.begin(), records.end(),
                   [&](const LogRecord& a, const LogRecord& b) { return key(a) < key(b); });
  return records;
}

void expect_same_pose(const Pose2& a, const Pose2& b) {
  EXPECT_NEAR(a.x_m, b.x_m, 1e-9);
  EXPECT_NEAR(a.y_m, b.y_m, 1e-9);
  EXPECT_NEAR(wrap_angle(a.yaw_rad - b.yaw_rad), 0.0, 1e-9);
}

void expect_same_record(const LogRecord& want, const LogRecord& got, double bbox_tolerance_px) {
  ASSERT_EQ(want.index(), got.index());
  EXPECT_NEAR(record_time_s(want) + kBagEpochS, record_time_s(got), 1e-6);
  if (const auto* w = std::get_if<ScanRecord>(&want)) {
    const auto& g = std::get<ScanRecord>(got);
    EXPECT_EQ(w->lidar, g.lidar);
    ASSERT_EQ(w->ranges_m.size(), g.ranges_m.size());
    for (std::size_t i = 0; i < w->ranges_m.size(); ++i) {
      if (std::isnan(w->ranges_m[i])) {
        EXPECT_TRUE(std::isnan(g.ranges_m[i])) << "beam " << i;
      } else {
        EXPECT_NEAR(w->ranges_m[i], g.ranges_m[i], 1e-6 * std::max(1.0, w->ranges_m[i])) << "beam " << i;
      }
    }
  } else if (const auto* wd = std::get_if<DetectionsRecord>(&want)) {
    const auto& gd = std::get<DetectionsRecord>(got);
    EXPECT_EQ(wd->camera, gd.camera);
    ASSERT_EQ(wd->objects.size(), gd.objects.size());
    for (std::size_t i = 0; i < wd->objects.size(); ++i) {
      EXPECT_EQ(wd->objects[i].class_name, gd.objects[i].class_name);
      EXPECT_DOUBLE_EQ(wd->objects[i].confidence, gd.objects[i].confidence);
      for (int k = 0; k < 4; ++k)
        EXPECT_NEAR(wd->objects[i].bbox_px[k], gd.objects[i].bbox_px[k], bbox_tolerance_px);
    }
  } else if (const auto* wo = std::get_if<OdomRecord>(&want)) {
    expect_same_pose(wo->pose, std::get<OdomRecord>(got).pose);
  } else {
    expect_same_pose(std::get<GroundTruthRecord>(want).pose, std::get<GroundTruthRecord>(got).pose);
  }
}

void expect_same_header(const LogHeader& want, const LogHeader& got) {
  ASSERT_EQ(want.lidars.size(), got.lidars.size());
  for (std::size_t i = 0; i < want.lidars.size(); ++i) {
    const LidarInfo& w = want.lidars[i];
    const LidarInfo& g = got.lidars[i];
    EXPECT_EQ(w.id, g.id);
    EXPECT_EQ(w.count, g.count);
    expect_same_pose(w.pose, g.pose);
    EXPECT_NEAR(w.angle_min_rad, g.angle_min_rad, 1e-6);
    EXPECT_NEAR(w.angle_max_rad, g.angle_max_rad, 1e-6);
    EXPECT_NEAR(w.range_min_m, g.range_min_m, 1e-6);
    EXPECT_NEAR(w.range_max_m, g.range_max_m, 1e-6);
  }
  ASSERT_EQ(want.cameras.size(), got.cameras.size());
  for (std::size_t i = 0; i < want.cameras.size(); ++i) {
    const CameraInfo& w = want.cameras[i];
    const CameraInfo& g = got.cameras[i];
    EXPECT_EQ(w.id, g.id);
    EXPECT_EQ(w.width_px, g.width_px);
    EXPECT_EQ(w.height_px, g.height_px);
    EXPECT_DOUBLE_EQ(w.fx_px, g.fx_px);
    EXPECT_DOUBLE_EQ(w.fy_px, g.fy_px);
    EXPECT_DOUBLE_EQ(w.cx_px, g.cx_px);
    EXPECT_DOUBLE_EQ(w.cy_px, g.cy_px);
    expect_same_pose(w.pose, g.pose);
  }
}

}  // namespace

std::filesystem::path demo_map() {
  return source_dir() / "maps" / "demo-office" / "demo-office.floorcue.json";
}

const std::filesystem::path& simulated_log() {
  static const std::filesystem::path log = []() -> std::filesystem::path {
    const std::filesystem::path out = work_dir() / "simulated.jsonl";
    const CommandResult r = run_floorcue("simulate " + shell_quote(demo_map()) + " -o " + shell_quote(out) +
                                         " --duration 4 --seed 4 -q");
    if (r.exit_code != 0) {
      std::cerr << "floorcue simulate failed: " << r.err << "\n";
      return {};
    }
    return out;
  }();
  return log;
}

// Each bag is made on first use only: every test runs in a process of its own (ctest).
const std::filesystem::path& ros1_bag() {
  static const std::filesystem::path bag =
      convert(python_with_module("rosbag"), "log_to_ros1_bag.py", "log.bag",
              "--classes " + demo_class_list() + " --shuffle 7");
  return bag;
}

const std::filesystem::path& ros2_bag() {
  static const std::filesystem::path bag =
      convert(python_with_module("sqlite3"), "log_to_ros2_bag.py", "log_ros2", "--shuffle 7");
  return bag;
}

rosbag::BagImportOptions ros1_import_options() {
  rosbag::BagImportOptions o;
  o.scans = scan_topics();
  o.odom_topic = "/odom";
  o.detections = {{"/yolo", ""}};
  o.ground_truth_topic = "/ground_truth";
  for (const ObjectClass& c : load_semantic_map(demo_map()).classes) o.class_names.push_back(c.name);
  return o;
}

rosbag::BagImportOptions ros2_import_options() {
  rosbag::BagImportOptions o;
  o.scans = scan_topics();
  o.odom_topic = "/odom";
  for (const char* cam : {"cam0", "cam1", "cam2", "cam3"})
    o.detections.push_back({"/" + std::string(cam) + "/detections", ""});
  o.ground_truth_topic = "/ground_truth";
  return o;
}

void expect_same_log(const std::filesystem::path& original, const rosbag::BagImport& imported,
                     double bbox_tolerance_px) {
  LogReader reader(original);
  std::vector<LogRecord> want;
  while (std::optional<LogRecord> r = reader.next()) {
    // Text records (docs/log-text-records.md) have no topic in these bags: the importer does
    // not read nmcl_msgs/TextArray yet.
    if (!std::holds_alternative<TextRecord>(*r)) want.push_back(std::move(*r));
  }
  expect_same_header(reader.header(), imported.header);
  ASSERT_EQ(want.size(), imported.records.size());
  want = canonical(std::move(want));
  const std::vector<LogRecord> got = canonical(imported.records);
  for (std::size_t i = 0; i < want.size(); ++i) {
    SCOPED_TRACE("record " + std::to_string(i));
    expect_same_record(want[i], got[i], bbox_tolerance_px);
    if (::testing::Test::HasFailure()) return;  // one record's differences are enough to read
  }
}

}  // namespace floorcue::test
