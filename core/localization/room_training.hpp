#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/localization/detection_frame.hpp"
#include "core/localization/room_classifier.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue {

struct RoomTrainingConfig {
  int k = 5;                        // neighbours that vote
  DetectionConfig detections;       // tau per class, as the localizer uses them
  double max_ground_truth_gap_s = 0.5;  // a frame is labelled by a ground truth at most this far in time
};

struct RoomTrainingReport {
  size_t frames = 0;             // detection frames read (all cameras at one timestamp)
  size_t empty_frames = 0;       // without any confident detection (not used)
  size_t no_ground_truth = 0;    // no ground-truth pose near enough in time
  size_t outside_rooms = 0;      // ground truth in no room with a category
  std::map<std::string, size_t> samples_per_category;
};

// Trains the room-category classifier of Sec. III-F from logs with ground truth: every
// detection frame with at least one confident detection becomes a sample, labelled by the
// category of the room (of level `level_index`) that the ground-truth pose at the frame's time
// lies in (the nearest ground-truth record, before or after).
[[nodiscard]] RoomClassifier train_room_classifier(const SemanticMap& map, size_t level_index,
                                                   const std::vector<std::filesystem::path>& logs,
                                                   const RoomTrainingConfig& config, RoomTrainingReport* report = nullptr);

}  // namespace floorcue
