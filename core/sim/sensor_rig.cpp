#include "core/sim/sensor_rig.hpp"

#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

#include "core/common/error.hpp"
#include "core/common/json_text.hpp"
#include "core/common/schema.hpp"
#include "core/log/log_writer.hpp"

namespace floorcue::sim {

namespace {

using Json = nlohmann::ordered_json;
constexpr const char* kRigFormat = "floorcue-sensor-rig";

Pose2 pose_of(const Json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

}  // namespace

LogHeader SensorRig::log_header(const std::string& notes) const {
  LogHeader h;
  h.robot = robot;
  h.notes = notes;
  h.lidars = lidars;
  h.cameras = cameras;
  return h;
}

SensorRig youbot_rig() {
  SensorRig rig;
  rig.robot = "youbot (simulated)";
  constexpr double kAngle = 2.268928050994873;
  rig.lidars = {{"front_laser", {0.25, 0.155, 0.785}, -kAngle, kAngle, 1041, 0.1, 30.0},
                {"rear_laser", {-0.25, -0.155, -2.356}, -kAngle, kAngle, 1041, 0.1, 30.0}};
  const double pi = std::numbers::pi;
  rig.cameras = {{"cam0",
                  640,
                  480,
                  614.6570434570312,
                  614.308349609375,
                  326.6780090332031,
                  242.25645446777344,
                  {0, 0, 0}},
                 {"cam1",
                  640,
                  480,
                  380.07025146484375,
                  379.66119384765625,
                  324.4729919433594,
                  237.78517150878906,
                  {0, 0, -pi / 2}},
                 {"cam2",
                  640,
                  480,
                  380.07025146484375,
                  379.66119384765625,
                  324.4729919433594,
                  237.78517150878906,
                  {0, 0, pi}},
                 {"cam3",
                  640,
                  480,
                  380.07025146484375,
                  379.66119384765625,
                  324.4729919433594,
                  237.78517150878906,
                  {0, 0, pi / 2}}};
  return rig;
}

SensorRig parse_sensor_rig(std::string_view text, const std::string& file) {
  const Json j = parse_json(text, file);
  require_schema(j, "sensor-rig.schema.json", file, text);
  const JsonLineIndex lines(text);
  auto fail = [&](const std::string& pointer, const std::string& message) {
    throw Error(message, {file, lines.line_of(pointer), 0, pointer});
  };
  SensorRig rig;
  read_if_present(j, "robot", rig.robot);
  read_if_present(j, "radius_m", rig.radius_m);
  read_if_present(j, "speed_mps", rig.speed_mps);
  read_if_present(j, "turn_rate_rad_s", rig.turn_rate_rad_s);
  if (const auto it = j.find("rates_hz"); it != j.end()) {
    read_if_present(*it, "odometry", rig.odometry_hz);
    read_if_present(*it, "lidar", rig.lidar_hz);
    read_if_present(*it, "camera", rig.camera_hz);
  }
  std::set<std::string> ids;
  const Json& lidars = j.at("lidars");
  for (size_t i = 0; i < lidars.size(); ++i) {
    const Json& l = lidars[i];
    LidarInfo info{l.at("id").get<std::string>(),   pose_of(l.at("pose")),    l.at("angle_min").get<double>(),
                   l.at("angle_max").get<double>(), l.at("count").get<int>(), l.at("range_min").get<double>(),
                   l.at("range_max").get<double>()};
    const std::string at = "/lidars/" + std::to_string(i);
    if (!ids.insert(info.id).second) fail(at + "/id", "sensor id \"" + info.id + "\" is used twice");
    if (!(info.angle_max_rad > info.angle_min_rad)) fail(at + "/angle_max", "expected angle_max > angle_min");
    if (!(info.range_max_m > info.range_min_m)) fail(at + "/range_max", "expected range_max > range_min");
    rig.lidars.push_back(info);
  }
  const Json& cameras = j.at("cameras");
  for (size_t i = 0; i < cameras.size(); ++i) {
    const Json& c = cameras[i];
    CameraInfo info{c.at("id").get<std::string>(), c.at("width").get<int>(), c.at("height").get<int>(),
                    c.at("fx").get<double>(),      c.at("fy").get<double>(), c.at("cx").get<double>(),
                    c.at("cy").get<double>(),      pose_of(c.at("pose"))};
    if (!ids.insert(info.id).second)
      fail("/cameras/" + std::to_string(i) + "/id", "sensor id \"" + info.id + "\" is used twice");
    rig.cameras.push_back(info);
  }
  if (const auto it = j.find("odometry_noise"); it != j.end()) {
    read_if_present(*it, "translation_noise", rig.odometry.translation_noise);
    read_if_present(*it, "rotation_noise", rig.odometry.rotation_noise);
    read_if_present(*it, "scale_bias_sigma", rig.odometry.scale_bias_sigma);
    read_if_present(*it, "yaw_drift_rad_per_m", rig.odometry.yaw_drift_rad_per_m);
    read_if_present(*it, "scale_ou_sigma", rig.odometry.scale_ou_sigma);
    read_if_present(*it, "scale_ou_length_m", rig.odometry.scale_ou_length_m);
    read_if_present(*it, "slip_ou_sigma", rig.odometry.slip_ou_sigma);
    read_if_present(*it, "slip_ou_length_m", rig.odometry.slip_ou_length_m);
    read_if_present(*it, "heading_ou_sigma_rad_per_m", rig.odometry.heading_ou_sigma_rad_per_m);
    read_if_present(*it, "heading_ou_length_m", rig.odometry.heading_ou_length_m);
    read_if_present(*it, "rotation_ou_sigma", rig.odometry.rotation_ou_sigma);
    read_if_present(*it, "rotation_ou_length_rad", rig.odometry.rotation_ou_length_rad);
  }
  if (const auto it = j.find("lidar_noise"); it != j.end()) {
    read_if_present(*it, "range_sigma_m", rig.lidar_noise.range_sigma_m);
    read_if_present(*it, "dropout_probability", rig.lidar_noise.dropout_probability);
    read_if_present(*it, "spurious_probability", rig.lidar_noise.spurious_probability);
    read_if_present(*it, "resolution_m", rig.lidar_noise.resolution_m);
  }
  if (const auto it = j.find("detector"); it != j.end()) {
    DetectorModel& d = rig.detector;
    read_if_present(*it, "max_range_m", d.max_range_m);
    read_if_present(*it, "detection_probability", d.detection_probability);
    read_if_present(*it, "min_visible_fraction", d.min_visible_fraction);
    read_if_present(*it, "confidence_mean", d.confidence_mean);
    read_if_present(*it, "confidence_sigma", d.confidence_sigma);
    read_if_present(*it, "false_positives_per_image", d.false_positives_per_image);
    read_if_present(*it, "false_positive_confidence_mean", d.false_positive_confidence_mean);
    read_if_present(*it, "confusion_probability", d.confusion_probability);
    read_if_present(*it, "bbox_sigma_px", d.bbox_sigma_px);
  }
  if (const auto it = j.find("text_reader"); it != j.end()) {
    TextReaderModel& t = rig.text_reader;
    read_if_present(*it, "enabled", t.enabled);
    read_if_present(*it, "max_range_m", t.reading.max_range_m);
    read_if_present(*it, "min_range_m", t.reading.min_range_m);
    read_if_present(*it, "max_angle_rad", t.reading.max_angle_rad);
    read_if_present(*it, "read_probability", t.read_probability);
    read_if_present(*it, "partial_probability", t.partial_probability);
    read_if_present(*it, "confusion_probability", t.confusion_probability);
    read_if_present(*it, "spurious_per_image", t.spurious_per_image);
    read_if_present(*it, "confidence_mean", t.confidence_mean);
    read_if_present(*it, "confidence_sigma", t.confidence_sigma);
    read_if_present(*it, "spurious_confidence_mean", t.spurious_confidence_mean);
    read_if_present(*it, "bbox_sigma_px", t.bbox_sigma_px);
    read_if_present(*it, "sign_width_m", t.sign_width_m);
  }
  return rig;
}

SensorRig load_sensor_rig(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read the sensor rig", {path.string()});
  std::ostringstream text;
  text << in.rdbuf();
  return parse_sensor_rig(text.str(), path.string());
}

Json to_json(const SensorRig& rig) {
  Json j;
  j["format"] = kRigFormat;
  j["version"] = 1;
  j["robot"] = rig.robot;
  j["radius_m"] = rig.radius_m;
  j["speed_mps"] = rig.speed_mps;
  j["turn_rate_rad_s"] = rig.turn_rate_rad_s;
  j["rates_hz"] = {{"odometry", rig.odometry_hz}, {"lidar", rig.lidar_hz}, {"camera", rig.camera_hz}};
  j["lidars"] = Json::array();
  for (const LidarInfo& l : rig.lidars) j["lidars"].push_back(sensor_json(l));
  j["cameras"] = Json::array();
  for (const CameraInfo& c : rig.cameras) j["cameras"].push_back(sensor_json(c));
  const OdometryNoise& o = rig.odometry;
  j["odometry_noise"] = {{"translation_noise", o.translation_noise},
                         {"rotation_noise", o.rotation_noise},
                         {"scale_bias_sigma", o.scale_bias_sigma},
                         {"yaw_drift_rad_per_m", o.yaw_drift_rad_per_m},
                         {"scale_ou_sigma", o.scale_ou_sigma},
                         {"scale_ou_length_m", o.scale_ou_length_m},
                         {"slip_ou_sigma", o.slip_ou_sigma},
                         {"slip_ou_length_m", o.slip_ou_length_m},
                         {"heading_ou_sigma_rad_per_m", o.heading_ou_sigma_rad_per_m},
                         {"heading_ou_length_m", o.heading_ou_length_m},
                         {"rotation_ou_sigma", o.rotation_ou_sigma},
                         {"rotation_ou_length_rad", o.rotation_ou_length_rad}};
  const LidarNoise& n = rig.lidar_noise;
  j["lidar_noise"] = {{"range_sigma_m", n.range_sigma_m},
                      {"dropout_probability", n.dropout_probability},
                      {"spurious_probability", n.spurious_probability},
                      {"resolution_m", n.resolution_m}};
  const DetectorModel& d = rig.detector;
  j["detector"] = {{"max_range_m", d.max_range_m},
                   {"detection_probability", d.detection_probability},
                   {"min_visible_fraction", d.min_visible_fraction},
                   {"confidence_mean", d.confidence_mean},
                   {"confidence_sigma", d.confidence_sigma},
                   {"false_positives_per_image", d.false_positives_per_image},
                   {"false_positive_confidence_mean", d.false_positive_confidence_mean},
                   {"confusion_probability", d.confusion_probability},
                   {"bbox_sigma_px", d.bbox_sigma_px}};
  const TextReaderModel& t = rig.text_reader;
  j["text_reader"] = {{"enabled", t.enabled},
                      {"max_range_m", t.reading.max_range_m},
                      {"min_range_m", t.reading.min_range_m},
                      {"max_angle_rad", t.reading.max_angle_rad},
                      {"read_probability", t.read_probability},
                      {"partial_probability", t.partial_probability},
                      {"confusion_probability", t.confusion_probability},
                      {"spurious_per_image", t.spurious_per_image},
                      {"confidence_mean", t.confidence_mean},
                      {"confidence_sigma", t.confidence_sigma},
                      {"spurious_confidence_mean", t.spurious_confidence_mean},
                      {"bbox_sigma_px", t.bbox_sigma_px},
                      {"sign_width_m", t.sign_width_m}};
  return j;
}

}  // namespace floorcue::sim
