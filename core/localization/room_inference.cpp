#include "core/localization/room_inference.hpp"

#include <algorithm>

namespace floorcue {

RoomInference::RoomInference(const RoomClassifier& classifier, std::vector<std::string> map_classes,
                             double min_probability)
    : classifier_(classifier),
      map_classes_(std::move(map_classes)),
      min_probability_(min_probability),
      sum_(classifier.categories.size(), 0.0) {}

bool RoomInference::add_frame(const std::vector<float>& class_counts) {
  if (std::all_of(class_counts.begin(), class_counts.end(), [](float c) { return c == 0.0F; })) return false;
  const std::vector<double> p = classifier_.probabilities(classifier_.features(map_classes_, class_counts));
  for (size_t i = 0; i < p.size(); ++i) sum_[i] += p[i];
  ++frames_;
  return true;
}

RoomInference::Decision RoomInference::decide() const {
  Decision d;
  d.frames = frames_;
  if (frames_ == 0 || sum_.empty()) return d;
  const auto best = std::max_element(sum_.begin(), sum_.end());  // first of equals: deterministic
  d.category = classifier_.categories[static_cast<size_t>(best - sum_.begin())];
  d.probability = *best / frames_;
  d.confident = d.probability >= min_probability_;
  return d;
}

}  // namespace floorcue
