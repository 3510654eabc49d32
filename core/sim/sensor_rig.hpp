#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/log/log_records.hpp"
#include "core/sim/text_reader.hpp"

namespace floorcue::sim {

// How far the simulated wheel odometry drifts from the true motion. Every increment of the
// true motion (in the robot frame, per odometry period) is scaled by (1 + bias + slow + noise):
// the bias is drawn once per log, the noise per increment, and the slow errors are
// Ornstein-Uhlenbeck processes over the distance driven (or the angle turned), as real wheel
// odometry errs: a scale that wanders with the floor and the load, lateral slip and heading
// drift while driving straight (notes/simulation-realism.md). They are not the localizer's
// motion model (white Gaussian noise per update), so a filter is not judged on logs that
// agree with it by construction.
struct OdometryNoise {
  double translation_noise = 0.02;     // std of the per-increment scale error, metres per metre
  double rotation_noise = 0.02;        // std of the per-increment scale error, radians per radian
  double scale_bias_sigma = 0.01;      // std of the per-log scale bias of translation
  double yaw_drift_rad_per_m = 0.005;  // std of the per-log yaw drift per metre driven
  // Slowly varying errors: the stationary std and the correlation length of each process.
  double scale_ou_sigma = 0.04;        // translation scale error, metres per metre
  double scale_ou_length_m = 10.0;
  double slip_ou_sigma = 0.02;         // sideways slip, metres per metre driven
  double slip_ou_length_m = 3.0;
  double heading_ou_sigma_rad_per_m = 0.01;  // heading drift, radians per metre driven
  double heading_ou_length_m = 5.0;
  double rotation_ou_sigma = 0.03;     // rotation scale error, radians per radian
  double rotation_ou_length_rad = 6.283185307;

  // Odometry that is the true motion (tests).
  [[nodiscard]] static OdometryNoise exact() {
    OdometryNoise n;
    n.translation_noise = n.rotation_noise = n.scale_bias_sigma = n.yaw_drift_rad_per_m = 0.0;
    n.scale_ou_sigma = n.slip_ou_sigma = n.heading_ou_sigma_rad_per_m = n.rotation_ou_sigma = 0.0;
    return n;
  }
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
  TextReaderModel text_reader;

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
