#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/localization/camera_model.hpp"
#include "core/log/log_records.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue {

// How the detections of a class are used (paper Sec. III-D, III-E).
struct DetectionConfig {
  // tau for classes whose map entry has no confidence threshold.
  double default_confidence_threshold = 0.5;
  // Per class name, overrides the map's threshold.
  std::map<std::string, double> confidence_thresholds;
};

// A semantic cue: a confident detection of a static class, as the class index in the map and
// the bearing of its cone's centre in the robot's base frame (Sec. III-D).
struct SemanticCue {
  int class_index = 0;
  double bearing_rad = 0.0;
};

// One semantic observation z^S: the detection records of all cameras that share a timestamp
// (one image per camera), interpreted.
struct DetectionFrame {
  double t_s = 0.0;
  std::vector<SemanticCue> cues;             // static classes, above their tau
  std::vector<DetectionCone> dynamic_cones;  // dynamic classes, above their tau (mask LiDAR beams)
  std::vector<float> class_counts;           // confident detections per map class (Sec. III-F feature)
  int unknown_class_detections = 0;          // class names not in the map (ignored)
  [[nodiscard]] bool empty() const { return cues.empty() && dynamic_cones.empty(); }
};

// Turns detection records into DetectionFrames: drops detections below their class's
// threshold tau and of classes unknown to the map, sends dynamic classes to the LiDAR mask
// and never to the semantic model, and computes bearings with the spec's camera model.
class DetectionInterpreter {
 public:
  DetectionInterpreter(const std::vector<ObjectClass>& classes, const LogHeader& header, const DetectionConfig& config);

  [[nodiscard]] DetectionFrame start_frame(double t_s) const;
  void add(const DetectionsRecord& record, DetectionFrame& frame) const;
  [[nodiscard]] double threshold(int class_index) const { return thresholds_[static_cast<size_t>(class_index)]; }
  [[nodiscard]] bool dynamic(int class_index) const { return dynamic_[static_cast<size_t>(class_index)]; }

 private:
  std::map<std::string, int> class_index_;
  std::vector<double> thresholds_;
  std::vector<bool> dynamic_;
  std::vector<CameraInfo> cameras_;
};

}  // namespace floorcue
