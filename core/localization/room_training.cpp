#include "core/localization/room_training.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/common/error.hpp"
#include "core/log/log_reader.hpp"

namespace floorcue {

namespace {

struct TimedPose {
  double t_s;
  Pose2 pose;
};

// Reads one log: its detection frames and its ground truth.
void read_log(const std::filesystem::path& path, const SemanticMap& map, const DetectionConfig& config,
              std::vector<DetectionFrame>& frames, std::vector<TimedPose>& truth) {
  LogReader reader(path);
  const DetectionInterpreter interpreter(map.classes, reader.header(), config);
  std::optional<DetectionFrame> pending;
  while (auto record = reader.next()) {
    const double t = record_time_s(*record);
    if (pending && t != pending->t_s) {
      frames.push_back(std::move(*pending));
      pending.reset();
    }
    if (const auto* d = std::get_if<DetectionsRecord>(&*record)) {
      if (!pending) pending = interpreter.start_frame(t);
      interpreter.add(*d, *pending);
    } else if (const auto* g = std::get_if<GroundTruthRecord>(&*record)) {
      truth.push_back({g->t_s, g->pose});
    }
  }
  if (pending) frames.push_back(std::move(*pending));
}

const TimedPose* nearest(const std::vector<TimedPose>& truth, double t_s) {
  const auto it = std::lower_bound(truth.begin(), truth.end(), t_s,
                                   [](const TimedPose& p, double t) { return p.t_s < t; });
  const TimedPose* best = nullptr;
  if (it != truth.end()) best = &*it;
  if (it != truth.begin() && (best == nullptr || t_s - std::prev(it)->t_s < best->t_s - t_s)) best = &*std::prev(it);
  return best;
}

std::string category_at(const Level& level, const Pose2& pose) {
  for (const int id : level.rooms_at({pose.x_m, pose.y_m})) {
    const Room* room = level.find_room(id);
    if (room != nullptr && !room->category.empty()) return room->category;
  }
  return "";
}

}  // namespace

RoomClassifier train_room_classifier(const SemanticMap& map, size_t level_index,
                                     const std::vector<std::filesystem::path>& logs, const RoomTrainingConfig& config,
                                     RoomTrainingReport* report) {
  if (level_index >= map.levels.size()) throw Error("the map has no level " + std::to_string(level_index));
  const Level& level = map.levels[level_index];
  RoomClassifier classifier;
  classifier.k = config.k;
  for (const ObjectClass& c : map.classes) classifier.classes.push_back(c.name);
  classifier.categories = map.categories;
  RoomTrainingReport local;
  RoomTrainingReport& r = report != nullptr ? *report : local;
  for (const auto& path : logs) {
    std::vector<DetectionFrame> frames;
    std::vector<TimedPose> truth;
    read_log(path, map, config.detections, frames, truth);
    for (const DetectionFrame& f : frames) {
      ++r.frames;
      if (std::all_of(f.class_counts.begin(), f.class_counts.end(), [](float c) { return c == 0.0F; })) {
        ++r.empty_frames;
        continue;
      }
      const TimedPose* gt = nearest(truth, f.t_s);
      if (gt == nullptr || std::abs(gt->t_s - f.t_s) > config.max_ground_truth_gap_s) {
        ++r.no_ground_truth;
        continue;
      }
      const std::string category = category_at(level, gt->pose);
      const int index = map.category_index(category);
      if (index < 0) {
        ++r.outside_rooms;
        continue;
      }
      classifier.samples.push_back({index, f.class_counts});
      ++r.samples_per_category[category];
    }
  }
  if (classifier.samples.empty()) {
    throw Error("no training sample: no detection frame had ground truth inside a room with a category");
  }
  return classifier;
}

}  // namespace floorcue
