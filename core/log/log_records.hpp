#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/common/pose2.hpp"

namespace floorcue {

// The sensor log, version 1 (../shared/spec/log-format-v1.md; schemas/log-record.schema.json).
// SI units; poses are [x, y, yaw]. These types are what the reader returns and the writer takes.

inline constexpr const char* kLogFormat = "floorcue-log";
inline constexpr int kLogVersion = 1;

// A 2D LiDAR of the rig. Beam i points at angle_min + i (angle_max - angle_min) / (count - 1)
// in the sensor frame; the sensor's planar pose in `base` is `pose`.
struct LidarInfo {
  std::string id;
  Pose2 pose;
  double angle_min_rad = 0.0;
  double angle_max_rad = 0.0;
  int count = 0;
  double range_min_m = 0.0;
  double range_max_m = 0.0;

  [[nodiscard]] double beam_angle_rad(int i) const {
    if (count < 2) return angle_min_rad;
    return angle_min_rad + i * (angle_max_rad - angle_min_rad) / (count - 1);
  }
  // A return is valid when finite and within [range_min, range_max] (spec: anything else,
  // including null, means "no return").
  [[nodiscard]] bool valid_range(double r_m) const {
    return std::isfinite(r_m) && r_m >= range_min_m && r_m <= range_max_m;
  }
  friend bool operator==(const LidarInfo&, const LidarInfo&) = default;
};

// A pinhole camera looking along its +x axis in the planar pose `pose` (in `base`); image
// column u grows to the right of the viewing direction.
struct CameraInfo {
  std::string id;
  int width_px = 0;
  int height_px = 0;
  double fx_px = 0.0;
  double fy_px = 0.0;
  double cx_px = 0.0;
  double cy_px = 0.0;
  Pose2 pose;

  // Bearing of image column u in the camera's planar frame (spec): atan2(cx - u, fx),
  // positive to the left.
  [[nodiscard]] double column_bearing_rad(double u_px) const { return std::atan2(cx_px - u_px, fx_px); }
  friend bool operator==(const CameraInfo&, const CameraInfo&) = default;
};

struct LogHeader {
  int version = kLogVersion;
  std::string robot;  // optional free text
  std::string notes;  // optional free text
  std::vector<LidarInfo> lidars;
  std::vector<CameraInfo> cameras;

  [[nodiscard]] int lidar_index(const std::string& id) const;   // -1 if absent
  [[nodiscard]] int camera_index(const std::string& id) const;  // -1 if absent
  friend bool operator==(const LogHeader&, const LogHeader&) = default;
};

// Cumulative wheel-odometry pose of `base` in `odom`.
struct OdomRecord {
  double t_s = 0.0;
  Pose2 pose;
  friend bool operator==(const OdomRecord&, const OdomRecord&) = default;
};

// One scan of header lidar `lidar` (an index into LogHeader::lidars); `ranges_m` has that
// lidar's `count` entries, NaN where the log has null.
struct ScanRecord {
  double t_s = 0.0;
  int lidar = 0;
  std::vector<double> ranges_m;
  friend bool operator==(const ScanRecord& a, const ScanRecord& b);
};

struct Detection {
  std::string class_name;  // matched to the map's class names as an exact string
  double confidence = 0.0;
  std::array<double, 4> bbox_px{};  // u_min, v_min, u_max, v_max
  friend bool operator==(const Detection&, const Detection&) = default;
};

// The detector's output for one image of header camera `camera` (an index).
struct DetectionsRecord {
  double t_s = 0.0;
  int camera = 0;
  std::vector<Detection> objects;
  friend bool operator==(const DetectionsRecord&, const DetectionsRecord&) = default;
};

// One string a text recogniser read (docs/log-text-records.md, an extension of log v1): where
// in the image it is, as a box in pixels or only as a bearing (or neither), and how sure.
struct TextRead {
  std::string text;
  double confidence = 0.0;
  std::optional<std::array<double, 4>> bbox_px;  // u_min, v_min, u_max, v_max
  std::optional<double> bearing_rad;             // in the camera's planar frame, positive to the left
  // The read's bearing: the box's centre column's, else the given bearing, else none.
  [[nodiscard]] std::optional<double> bearing(const CameraInfo& camera) const;
  friend bool operator==(const TextRead&, const TextRead&) = default;
};

// The text recogniser's output for one image of header camera `camera` (an index).
struct TextRecord {
  double t_s = 0.0;
  int camera = 0;
  std::vector<TextRead> reads;
  friend bool operator==(const TextRecord&, const TextRecord&) = default;
};

// The true pose of `base` in `map`: for evaluation only, never for localizing.
struct GroundTruthRecord {
  double t_s = 0.0;
  Pose2 pose;
  friend bool operator==(const GroundTruthRecord&, const GroundTruthRecord&) = default;
};

using LogRecord = std::variant<OdomRecord, ScanRecord, DetectionsRecord, GroundTruthRecord, TextRecord>;

[[nodiscard]] double record_time_s(const LogRecord& record);

}  // namespace floorcue
