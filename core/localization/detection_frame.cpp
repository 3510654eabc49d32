#include "core/localization/detection_frame.hpp"

namespace floorcue {

DetectionInterpreter::DetectionInterpreter(const std::vector<ObjectClass>& classes, const LogHeader& header,
                                           const DetectionConfig& config)
    : cameras_(header.cameras) {
  for (size_t i = 0; i < classes.size(); ++i) {
    const ObjectClass& c = classes[i];
    class_index_[c.name] = static_cast<int>(i);
    double tau = c.confidence_threshold.value_or(config.default_confidence_threshold);
    if (const auto it = config.confidence_thresholds.find(c.name); it != config.confidence_thresholds.end()) {
      tau = it->second;
    }
    thresholds_.push_back(tau);
    dynamic_.push_back(c.dynamic);
  }
}

DetectionFrame DetectionInterpreter::start_frame(double t_s) const {
  DetectionFrame frame;
  frame.t_s = t_s;
  frame.class_counts.assign(thresholds_.size(), 0.0F);
  return frame;
}

void DetectionInterpreter::add(const DetectionsRecord& record, DetectionFrame& frame) const {
  if (record.camera < 0 || static_cast<size_t>(record.camera) >= cameras_.size()) return;
  const CameraInfo& camera = cameras_[static_cast<size_t>(record.camera)];
  for (const Detection& d : record.objects) {
    const auto it = class_index_.find(d.class_name);
    if (it == class_index_.end()) {
      ++frame.unknown_class_detections;
      continue;
    }
    const int cls = it->second;
    if (d.confidence < threshold(cls)) continue;  // Sec. III-D: below tau, ignored
    frame.class_counts[static_cast<size_t>(cls)] += 1.0F;
    const DetectionCone cone = detection_cone(camera, d);
    if (dynamic(cls)) {
      frame.dynamic_cones.push_back(cone);
    } else {
      frame.cues.push_back({cls, cone.center_rad()});
    }
  }
}

}  // namespace floorcue
