#pragma once

#include <string>
#include <vector>

#include "core/localization/room_classifier.hpp"

namespace floorcue {

// Infers the room category the robot starts in (paper Sec. III-F) from its first detection
// frames: each non-empty frame is classified by the k-NN classifier, and the class
// probabilities are averaged over the frames (the reference uses its first 10
// classifications).
class RoomInference {
 public:
  struct Decision {
    std::string category;  // the most probable category, "" when no frame was classified
    double probability = 0.0;
    bool confident = false;  // probability >= min_probability
    int frames = 0;
  };

  // `map_classes` names the entries of the per-class counts that add_frame() receives.
  RoomInference(const RoomClassifier& classifier, std::vector<std::string> map_classes, double min_probability);

  // Adds one frame's per-class detection counts; frames without any detection carry no
  // information and are skipped. Returns whether the frame was used.
  bool add_frame(const std::vector<float>& class_counts);
  [[nodiscard]] int frames() const { return frames_; }
  [[nodiscard]] Decision decide() const;

 private:
  const RoomClassifier& classifier_;
  std::vector<std::string> map_classes_;
  double min_probability_;
  std::vector<double> sum_;
  int frames_ = 0;
};

}  // namespace floorcue
