#include "core/rosbag/bag_import.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "core/common/error.hpp"
#include "core/rosbag/frame_tree.hpp"
#include "core/rosbag/ros_messages.hpp"

namespace floorcue::rosbag {

namespace {

std::string derived_id(const std::string& topic) {
  std::string id = !topic.empty() && topic[0] == '/' ? topic.substr(1) : topic;
  std::replace(id.begin(), id.end(), '/', '_');
  return id;
}

struct ScanStream {
  TopicSpec spec;
  std::string frame_id;
  LidarInfo lidar;
  std::vector<ScanRecord> scans;
};

struct RawImage {
  double t_s = 0.0;
  std::string camera_id;
  std::string frame_id;
  std::vector<BoxMsg> boxes;
};

class Importer {
 public:
  Importer(BagReader& bag, const std::string& name, const BagImportOptions& o)
      : bag_(bag), name_(name), o_(o) {}

  BagImport run() {
    check_topics();
    std::set<std::string> wanted = input_topics();
    for (const BagTopic& t : bag_.topics())
      if (t.name == "/tf_static" || t.name == "/tf" || t.type == kCameraInfoType) wanted.insert(t.name);
    std::map<std::string, int> count;
    bag_.read(wanted, [&](const BagMessage& m) {
      const int n = ++count[m.topic];
      try {
        WireReader in(m.data, bag_.format());
        dispatch(m, in);
      } catch (const Error& e) {
        throw Error("topic " + m.topic + ", message " + std::to_string(n) + ": " + e.message(), {name_});
      }
    });
    return finish();
  }

 private:
  [[nodiscard]] const BagTopic* find_topic(const std::string& name) const {
    for (const BagTopic& t : bag_.topics())
      if (t.name == name) return &t;
    return nullptr;
  }

  void check_topic(const std::string& name, bool (*accepts)(const std::string&), const char* expected) const {
    const BagTopic* t = find_topic(name);
    if (!t) {
      std::string all;
      for (const BagTopic& b : bag_.topics()) all += (all.empty() ? "" : ", ") + b.name + " (" + b.type + ")";
      throw Error("topic " + name + " not in the bag; topics are: " + (all.empty() ? "none" : all), {name_});
    }
    if (!accepts(t->type))
      throw Error("topic " + name + " has type " + t->type + ", which floorcue cannot import as " + expected,
                  {name_});
    if (t->message_count == 0) throw Error("topic " + name + " has no messages", {name_});
  }

  void check_topics() const {
    if (o_.scans.empty()) throw Error("no --scan topic: a log needs at least one lidar", {name_});
    if (o_.odom_topic.empty()) throw Error("no --odom topic", {name_});
    for (const TopicSpec& s : o_.scans) check_topic(s.topic, is_scan_type, "scans (sensor_msgs/LaserScan)");
    check_topic(
        o_.odom_topic, [](const std::string& t) { return t == "nav_msgs/Odometry"; },
        "odometry (nav_msgs/Odometry)");
    for (const TopicSpec& d : o_.detections)
      check_topic(d.topic, is_detections_type,
                  "detections (vision_msgs/Detection2DArray, nmcl_msgs/YoloCombinedArray)");
    if (!o_.ground_truth_topic.empty())
      check_topic(o_.ground_truth_topic, is_pose_type,
                  "ground truth (geometry_msgs/PoseStamped, PoseWithCovarianceStamped, nav_msgs/Odometry)");
  }

  [[nodiscard]] std::set<std::string> input_topics() {
    std::set<std::string> topics{o_.odom_topic};
    for (const TopicSpec& s : o_.scans) {
      topics.insert(s.topic);
      ScanStream stream;
      stream.spec = s;
      stream.lidar.id = s.sensor_id.empty() ? derived_id(s.topic) : s.sensor_id;
      scans_.push_back(std::move(stream));
    }
    for (const TopicSpec& d : o_.detections) topics.insert(d.topic);
    if (!o_.ground_truth_topic.empty()) topics.insert(o_.ground_truth_topic);
    return topics;
  }

  static double stamp_or(double header_t_s, double bag_t_s) {
    return header_t_s > 0.0 ? header_t_s : bag_t_s;
  }

  void dispatch(const BagMessage& m, WireReader& in) {
    if (m.topic == "/tf_static" || m.topic == "/tf") {
      if (m.type != kTfType) return;
      for (const TransformMsg& t : decode_tf(in)) frames_.add(t, m.topic == "/tf_static");
    }
    if (m.type == kCameraInfoType) camera_infos_.emplace(m.topic, decode_camera_info(in));
    for (ScanStream& s : scans_)
      if (m.topic == s.spec.topic) add_scan(s, decode_laser_scan(in), m.bag_time_s);
    if (m.topic == o_.odom_topic) {
      const PoseMsg p = decode_pose(in, m.type);
      records_.emplace_back(OdomRecord{stamp_or(p.header.t_s, m.bag_time_s), planar_pose(p.pose)});
    } else if (m.topic == o_.ground_truth_topic) {
      const PoseMsg p = decode_pose(in, m.type);
      records_.emplace_back(GroundTruthRecord{stamp_or(p.header.t_s, m.bag_time_s), planar_pose(p.pose)});
    }
    for (const TopicSpec& d : o_.detections)
      if (m.topic == d.topic) add_detections(d, decode_detections(in, m.type), m.bag_time_s);
  }

  void add_scan(ScanStream& s, const LaserScanMsg& scan, double bag_t_s) {
    const int n = static_cast<int>(scan.ranges_m.size());
    if (s.scans.empty()) {
      s.frame_id = scan.header.frame_id;
      s.lidar.count = n;
      s.lidar.angle_min_rad = scan.angle_min_rad;
      // The log spaces beams evenly from angle_min to angle_max, ROS by angle_increment: angle_max
      // is kept when it agrees with the increment (it should), else derived from it.
      const double derived_max = scan.angle_min_rad + (n - 1) * scan.angle_increment_rad;
      const bool agrees =
          std::abs(derived_max - scan.angle_max_rad) <= std::abs(scan.angle_increment_rad) / 2.0;
      s.lidar.angle_max_rad = agrees ? scan.angle_max_rad : derived_max;
      s.lidar.range_min_m = scan.range_min_m;
      s.lidar.range_max_m = scan.range_max_m;
      if (n < 2) throw Error("a scan with " + std::to_string(n) + " beams");
    } else if (n != s.lidar.count) {
      throw Error("a scan of " + std::to_string(n) + " beams where the first had " +
                  std::to_string(s.lidar.count));
    }
    ScanRecord r{stamp_or(scan.header.t_s, bag_t_s), 0, scan.ranges_m};
    for (double& range : r.ranges_m)
      if (!std::isfinite(range)) range = std::numeric_limits<double>::quiet_NaN();
    s.scans.push_back(std::move(r));
  }

  void add_detections(const TopicSpec& spec, const std::vector<ImageDetectionsMsg>& images, double bag_t_s) {
    for (const ImageDetectionsMsg& image : images) {
      RawImage raw{stamp_or(image.header.t_s, bag_t_s), spec.sensor_id, image.header.frame_id, image.boxes};
      if (image.camera_index >= 0) raw.camera_id = "cam" + std::to_string(image.camera_index);
      if (raw.camera_id.empty()) raw.camera_id = raw.frame_id.empty() ? derived_id(spec.topic) : raw.frame_id;
      images_.push_back(std::move(raw));
    }
  }

  [[nodiscard]] BagImport finish();
  [[nodiscard]] Pose2 mount(const std::string& sensor, const std::string& frame, bool optical) const;
  [[nodiscard]] CameraInfo camera(const std::string& id, const std::string& frame) const;
  [[nodiscard]] std::string class_name(const BoxMsg& box, BagImport& out) const;

  BagReader& bag_;
  const std::string& name_;
  const BagImportOptions& o_;
  FrameTree frames_;
  std::map<std::string, CameraInfoMsg> camera_infos_;  // by topic
  std::vector<ScanStream> scans_;
  std::vector<RawImage> images_;
  std::vector<LogRecord> records_;  // odometry and ground truth
};

template <class Sensor>
const Sensor* rig_sensor(const std::vector<Sensor>& sensors, const std::string& id) {
  for (const Sensor& s : sensors)
    if (s.id == id) return &s;
  return nullptr;
}

Pose2 Importer::mount(const std::string& sensor, const std::string& frame, bool optical) const {
  if (const std::optional<Eigen::Isometry3d> base_T_frame = frames_.lookup(o_.base_frame, frame))
    return planar_pose(*base_T_frame, optical && is_optical_frame(frame));
  throw Error("sensor " + sensor + ": no transform from " + o_.base_frame + " to its frame \"" + frame +
                  "\" in /tf_static or /tf; give its mount with --rig (or another --base-frame)",
              {name_});
}

CameraInfo Importer::camera(const std::string& id, const std::string& frame) const {
  if (const CameraInfo* c = rig_sensor(o_.rig_cameras, id)) return *c;
  for (const auto& [topic, info] : camera_infos_) {
    const bool same_frame = !frame.empty() && info.header.frame_id == frame;
    if (!same_frame && topic.rfind("/" + id + "/", 0) != 0) continue;
    const std::string mount_frame = info.header.frame_id.empty() ? frame : info.header.frame_id;
    return CameraInfo{id,        info.width_px, info.height_px, info.k[0],
                      info.k[4], info.k[2],     info.k[5],      mount(id, mount_frame, true)};
  }
  throw Error("camera " + id + " (frame \"" + frame +
                  "\"): no sensor_msgs/CameraInfo of that frame or under /" + id +
                  "/, and no camera of that id in --rig",
              {name_});
}

std::string Importer::class_name(const BoxMsg& box, BagImport& out) const {
  const std::string& key = box.class_key;
  const bool numeric = !key.empty() && key.find_first_not_of("0123456789") == std::string::npos;
  // A name is kept; an index (or a numeric name, with --classes) is looked up.
  if (!box.class_is_index && !(numeric && !o_.class_names.empty())) return key;
  if (o_.class_names.empty()) {
    if (out.warnings.empty())
      out.warnings.push_back(
          "detections give class indices and no --classes was given: classes are written as numbers");
    return key;
  }
  const long index = numeric && key.size() < 10 ? std::stol(key) : -1;
  if (index < 0 || index >= static_cast<long>(o_.class_names.size()))
    throw Error("class index " + key + " is outside --classes (" + std::to_string(o_.class_names.size()) +
                    " classes)",
                {name_});
  return o_.class_names[static_cast<std::size_t>(index)];
}

BagImport Importer::finish() {
  BagImport out;
  out.header.robot = o_.robot;
  out.header.notes = o_.notes;
  for (std::size_t i = 0; i < scans_.size(); ++i) {
    ScanStream& s = scans_[i];
    const LidarInfo* fixed = rig_sensor(o_.rig_lidars, s.lidar.id);
    s.lidar.pose = fixed ? fixed->pose : mount(s.lidar.id, s.frame_id, false);
    out.header.lidars.push_back(s.lidar);
    for (ScanRecord& r : s.scans) {
      r.lidar = static_cast<int>(i);
      out.records.emplace_back(std::move(r));
    }
  }
  std::map<std::string, std::string> camera_frames;  // id -> frame of its first image; sorted by id
  for (const RawImage& image : images_) camera_frames.emplace(image.camera_id, image.frame_id);
  for (const auto& [id, frame] : camera_frames) out.header.cameras.push_back(camera(id, frame));
  for (const RawImage& image : images_) {
    DetectionsRecord r{image.t_s, out.header.camera_index(image.camera_id), {}};
    for (const BoxMsg& box : image.boxes) r.objects.push_back({class_name(box, out), box.score, box.bbox_px});
    out.records.emplace_back(std::move(r));
  }
  for (LogRecord& r : records_) out.records.push_back(std::move(r));
  // Headers give the sensor time; a bag stores messages as they arrived.
  std::stable_sort(out.records.begin(), out.records.end(), [](const LogRecord& a, const LogRecord& b) {
    return record_time_s(a) < record_time_s(b);
  });
  return out;
}

}  // namespace

TopicSpec parse_topic_spec(const std::string& text) {
  const std::size_t colon = text.rfind(':');
  if (colon == std::string::npos) return {text, ""};
  return {text.substr(0, colon), text.substr(colon + 1)};
}

BagImport import_bag(BagReader& bag, const std::string& bag_name, const BagImportOptions& options) {
  return Importer(bag, bag_name, options).run();
}

}  // namespace floorcue::rosbag
