#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace floorcue {

// The room-category classifier of the paper's hierarchical localization (Sec. III-F): a
// k-nearest-neighbour classifier whose feature vector r in R^M holds, for each of M object
// classes, the number of confident detections of that class in one frame (all cameras at
// one timestamp). File: NAME.rooms.knn.json (schemas/rooms-knn.schema.json).
struct RoomClassifier {
  static constexpr const char* kFormat = "floorcue-rooms-knn";
  static constexpr int kVersion = 1;

  struct Sample {
    int category = 0;           // index into `categories`
    std::vector<float> counts;  // one per class
    friend bool operator==(const Sample&, const Sample&) = default;
  };

  int k = 5;
  std::vector<std::string> classes;     // feature order (the map's class names)
  std::vector<std::string> categories;  // label names
  std::vector<Sample> samples;

  // Class probabilities for one feature vector: the share of each category among the k
  // nearest samples (Euclidean distance; ties broken by sample order, so the result is
  // deterministic); all zeros when there are no samples.
  [[nodiscard]] std::vector<double> probabilities(const std::vector<float>& counts) const;
  // Feature vector from per-class counts of another class list (matched by name; classes
  // the classifier does not know are dropped).
  [[nodiscard]] std::vector<float> features(const std::vector<std::string>& class_names,
                                            const std::vector<float>& counts) const;
  // The categories no sample has: the classifier can never infer them, so a robot starting
  // in such a room is found only by the uniform share of the hierarchical initialisation.
  [[nodiscard]] std::vector<std::string> untrained_categories() const;
  friend bool operator==(const RoomClassifier&, const RoomClassifier&) = default;
};

[[nodiscard]] nlohmann::ordered_json to_json(const RoomClassifier& classifier);
// Validates against the schema and the model's own consistency (feature lengths, category
// indices); errors name the file, line and JSON pointer.
[[nodiscard]] RoomClassifier parse_room_classifier(std::string_view text, const std::string& file);
[[nodiscard]] RoomClassifier load_room_classifier(const std::filesystem::path& path);
// Canonical JSON, written atomically.
void save_room_classifier(const RoomClassifier& classifier, const std::filesystem::path& path);

}  // namespace floorcue
