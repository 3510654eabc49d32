#include "core/rosbag/ros_messages.hpp"

#include <charconv>
#include <cmath>
#include <optional>

#include "core/common/error.hpp"

namespace floorcue::rosbag {

namespace {

// A float32 field as the double of its shortest decimal form (0.529f -> 0.529, not
// 0.52899998426...), so that the log shows the numbers the robot sent.
double f32_as_decimal(WireReader& in) {
  const float f = in.f32();
  if (!std::isfinite(f)) return static_cast<double>(f);
  char text[32];
  const auto [end, ec] = std::to_chars(text, text + sizeof text, f);
  double d = static_cast<double>(f);
  std::from_chars(text, end, d);
  return d;
}

Eigen::Vector3d read_vector3(WireReader& in) {
  const double x = in.f64();
  const double y = in.f64();
  const double z = in.f64();
  return {x, y, z};
}

Eigen::Isometry3d read_pose(WireReader& in) {  // geometry_msgs/Pose or Transform
  const Eigen::Vector3d p = read_vector3(in);
  const double qx = in.f64();
  const double qy = in.f64();
  const double qz = in.f64();
  const double qw = in.f64();
  Eigen::Quaterniond q(qw, qx, qy, qz);
  if (q.norm() < 1e-9) throw Error("a quaternion of norm 0");
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = q.normalized().toRotationMatrix();
  out.translation() = p;
  return out;
}

Eigen::Isometry3d read_pose_with_covariance(WireReader& in) {
  const Eigen::Isometry3d pose = read_pose(in);
  in.skip_f64(36);
  return pose;
}

Stamped read_header(WireReader& in) {
  Stamped h;
  h.t_s = in.header(h.frame_id);
  return h;
}

// vision_msgs/BoundingBox2D: centre (x, y, theta; ROS 2 nests x, y in a Point2D: same bytes)
// and size. The box is taken as axis-aligned in the image.
std::array<double, 4> read_bbox(WireReader& in) {
  const double cx = in.f64();
  const double cy = in.f64();
  (void)in.f64();  // theta
  const double sx = in.f64();
  const double sy = in.f64();
  return {cx - sx / 2.0, cy - sy / 2.0, cx + sx / 2.0, cy + sy / 2.0};
}

// vision_msgs/Detection2D, keeping its best hypothesis. ROS 1 (noetic): results carry an int64
// class id and the message ends with a sensor_msgs/Image; ROS 2 (humble on): a string class_id
// inside `hypothesis`, and the message ends with a string id.
std::optional<BoxMsg> read_detection2d(WireReader& in) {
  (void)read_header(in);
  std::optional<BoxMsg> best;
  const std::uint32_t n = in.sequence_length(8);
  for (std::uint32_t i = 0; i < n; ++i) {
    BoxMsg box;
    if (in.format() == WireFormat::kRos1) {
      box.class_key = std::to_string(in.i64());
      box.class_is_index = true;
    } else {
      box.class_key = in.str();
    }
    box.score = in.f64();
    (void)read_pose_with_covariance(in);
    if (!best || box.score > best->score) best = box;
  }
  const std::array<double, 4> bbox = read_bbox(in);
  if (in.format() == WireFormat::kRos1) {
    (void)read_header(in);  // source_img
    (void)in.u32();         // height
    (void)in.u32();         // width
    (void)in.str();         // encoding
    (void)in.u8();          // is_bigendian
    (void)in.u32();         // step
    in.skip_bytes(in.sequence_length(1));
  } else {
    (void)in.str();  // id
  }
  if (best) best->bbox_px = bbox;
  return best;
}

ImageDetectionsMsg read_detection2d_array(WireReader& in) {
  ImageDetectionsMsg image;
  image.header = read_header(in);
  const std::uint32_t n = in.sequence_length(8);
  for (std::uint32_t i = 0; i < n; ++i) {
    if (std::optional<BoxMsg> box = read_detection2d(in)) image.boxes.push_back(std::move(*box));
  }
  return image;
}

// nmcl_msgs/YoloCombinedArray (../shared/data/hsmcl-ros-msgs): a YoloArray per camera.
std::vector<ImageDetectionsMsg> read_yolo_combined(WireReader& in) {
  const Stamped outer = read_header(in);
  std::vector<ImageDetectionsMsg> images;
  const std::uint32_t views = in.sequence_length(8);
  for (std::uint32_t v = 0; v < views; ++v) {
    ImageDetectionsMsg image;
    image.header = read_header(in);
    if (image.header.t_s == 0.0) image.header.t_s = outer.t_s;
    image.camera_index = in.i16();
    const std::uint32_t n = in.sequence_length(8);
    for (std::uint32_t i = 0; i < n; ++i) {
      BoxMsg box;
      box.class_key = std::to_string(in.i16());
      box.class_is_index = true;
      for (double& c : box.bbox_px) c = static_cast<double>(in.i64());
      box.score = in.f64();
      image.boxes.push_back(std::move(box));
    }
    images.push_back(std::move(image));
  }
  return images;
}

}  // namespace

bool is_scan_type(const std::string& type) { return type == "sensor_msgs/LaserScan"; }

bool is_pose_type(const std::string& type) {
  return type == "nav_msgs/Odometry" || type == "geometry_msgs/PoseStamped" ||
         type == "geometry_msgs/PoseWithCovarianceStamped";
}

bool is_detections_type(const std::string& type) {
  return type == "vision_msgs/Detection2DArray" || type == "nmcl_msgs/YoloCombinedArray";
}

std::string normalize_type(const std::string& type) {
  const size_t slash = type.find("/msg/");
  if (slash == std::string::npos) return type;
  return type.substr(0, slash) + "/" + type.substr(slash + 5);
}

LaserScanMsg decode_laser_scan(WireReader& in) {
  LaserScanMsg m;
  m.header = read_header(in);
  m.angle_min_rad = f32_as_decimal(in);
  m.angle_max_rad = f32_as_decimal(in);
  m.angle_increment_rad = f32_as_decimal(in);
  (void)in.f32();  // time_increment
  (void)in.f32();  // scan_time
  m.range_min_m = f32_as_decimal(in);
  m.range_max_m = f32_as_decimal(in);
  const std::uint32_t n = in.sequence_length(4);
  m.ranges_m.resize(n);
  for (double& r : m.ranges_m) r = f32_as_decimal(in);
  return m;  // intensities are not read
}

PoseMsg decode_pose(WireReader& in, const std::string& type) {
  PoseMsg m;
  m.header = read_header(in);
  if (type == "nav_msgs/Odometry") {
    (void)in.str();  // child_frame_id
    m.pose = read_pose_with_covariance(in);
  } else if (type == "geometry_msgs/PoseWithCovarianceStamped") {
    m.pose = read_pose_with_covariance(in);
  } else if (type == "geometry_msgs/PoseStamped") {
    m.pose = read_pose(in);
  } else {
    throw Error("not a pose message type: " + type);
  }
  return m;
}

std::vector<TransformMsg> decode_tf(WireReader& in) {
  std::vector<TransformMsg> out;
  const std::uint32_t n = in.sequence_length(8);
  for (std::uint32_t i = 0; i < n; ++i) {
    TransformMsg t;
    t.header = read_header(in);
    t.child_frame_id = in.str();
    t.parent_T_child = read_pose(in);
    out.push_back(std::move(t));
  }
  return out;
}

CameraInfoMsg decode_camera_info(WireReader& in) {
  CameraInfoMsg m;
  m.header = read_header(in);
  m.height_px = static_cast<int>(in.u32());
  m.width_px = static_cast<int>(in.u32());
  (void)in.str();                                        // distortion_model
  in.skip_f64(static_cast<int>(in.sequence_length(8)));  // D
  for (double& k : m.k) k = in.f64();
  return m;  // R, P, binning and ROI are not needed
}

std::vector<ImageDetectionsMsg> decode_detections(WireReader& in, const std::string& type) {
  if (type == "vision_msgs/Detection2DArray") return {read_detection2d_array(in)};
  if (type == "nmcl_msgs/YoloCombinedArray") return read_yolo_combined(in);
  throw Error("not a detections message type: " + type);
}

}  // namespace floorcue::rosbag
