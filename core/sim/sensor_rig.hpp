#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/log/log_records.hpp"

namespace floorcue::sim {

// How far the simulated wheel odometry drifts from the true motion. Every increment of the
// true motion (in the robot frame, per odometry period) is scaled by (1 + bias + noise):
// the bias is drawn once per log, the noise per increment.
struct OdometryNoise {
  double translation_noise = 0.02;     // std of the per-increment scale error, metres per metre
  double rotation_noise = 0.02;        // std of the per-increment scale error, radians per radian
  double scale_bias_sigma = 0.01;      // std of the per-log scale bias of translation
  double yaw_drift_rad_per_m = 0.005;  // std of the per-log yaw drift per metre driven
};

// What a 2D LiDAR returns besides the true range (Hokuyo UTM-30LX: +-30 mm up to 10 m).
struct LidarNoise {
  double range_sigma_m = 0.015;         // Gaussian range noise
  double dropout_probability = 0.01;    // a beam returns nothing (null)
  double spurious_probability = 0.002;  // a beam returns a random short range (dust, glass)
  double resolution_m = 0.001;          // ranges are rounded to this (the sensor's 1 mm)
};

// The object detector (paper Sec. III-D: a YOLO detector per camera).
struct DetectorModel {
  double max_range_m = 7.0;             // objects farther than this are not detected
  double detection_probability = 0.85;  // near objects; falls linearly to half at max_range
  double min_visible_fraction = 0.2;    // of the object's sample points in line of sight
  double confidence_mean = 0.75;        // true detections: Gaussian, clipped to [0.05, 1]
  double confidence_sigma = 0.12;
  double false_positives_per_image = 0.05;  // Poisson rate; random class, box and bearing
  double false_positive_confidence_mean = 0.45;
  double confusion_probability = 0.03;  // a true detection gets another class of the map
  double bbox_sigma_px = 4.0;           // noise of the box's left and right columns
};

// The robot's sensors, their rates and noise: what `floorcue simulate --rig` reads
// (schemas/sensor-rig.schema.json). Lidars and cameras are described exactly as in the log
// header (../shared/spec/log-format-v1.md) and are copied into the simulated log's header.
struct SensorRig {
  std::string robot = "youbot";
  double radius_m = 0.3;   // footprint radius: the route keeps this far from obstacles
  double speed_mps = 0.4;  // cruise speed
  double turn_rate_rad_s = 0.6;
  double odometry_hz = 20.0;  // odometry and ground truth
  double lidar_hz = 10.0;     // every lidar scans at this rate, all at the same instants
  // Every camera delivers detections at this rate: on the paper's robot computer (Table VI)
  // YOLOv5s takes 57 ms per 320x240 image and the semantic update 55 ms, about 3.5 Hz for 4 cameras.
  double camera_hz = 3.5;
  std::vector<LidarInfo> lidars;
  std::vector<CameraInfo> cameras;
  OdometryNoise odometry;
  LidarNoise lidar_noise;
  DetectorModel detector;

  // The log header of a simulated log: the rig's sensors.
  [[nodiscard]] LogHeader log_header(const std::string& notes) const;
};

// The paper's robot (../shared/data/hsmcl-sensors): a Kuka YouBot with two Hokuyo UTM-30LX
// (1041 beams over +-2.2689 rad) and four 640x480 cameras at yaw 0, -pi/2, pi, pi/2.
[[nodiscard]] SensorRig youbot_rig();

// Reads a rig file; every field but the sensors is optional (defaults above). Errors name
// the file, line and JSON pointer.
[[nodiscard]] SensorRig parse_sensor_rig(std::string_view text, const std::string& file);
[[nodiscard]] SensorRig load_sensor_rig(const std::filesystem::path& path);
[[nodiscard]] nlohmann::ordered_json to_json(const SensorRig& rig);

}  // namespace floorcue::sim
