// floorcue train-rooms: the room-category classifier of the paper's Sec. III-F, from logs.

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/map_input.hpp"
#include "core/common/error.hpp"
#include "core/localization/localizer_config.hpp"
#include "core/localization/room_training.hpp"

namespace floorcue::cli {

namespace {

struct TrainRoomsOptions {
  std::string map;
  std::vector<std::string> logs;
  std::string output;
  int k = 5;
  std::string config;
  std::string level;
};

int run_train_rooms(const TrainRoomsOptions& o) {
  const LoadedMap loaded = load_map_input(o.map);
  print_import_warnings(loaded, std::cerr);
  const size_t level = level_index(loaded.map, o.level);
  RoomTrainingConfig config;
  config.k = o.k;
  if (!o.config.empty()) config.detections = load_localizer_config(o.config).semantic.detections;
  std::vector<std::filesystem::path> logs(o.logs.begin(), o.logs.end());
  RoomTrainingReport report;
  const RoomClassifier classifier = train_room_classifier(loaded.map, level, logs, config, &report);
  save_room_classifier(classifier, o.output);
  std::printf(
      "frames:   %zu (%zu without confident detections, %zu without ground truth, %zu outside rooms)\n",
      report.frames, report.empty_frames, report.no_ground_truth, report.outside_rooms);
  for (const auto& [category, n] : report.samples_per_category)
    std::printf("  %-12s %zu samples\n", category.c_str(), n);
  std::printf("wrote %s (k = %d, %zu samples)\n", o.output.c_str(), classifier.k, classifier.samples.size());
  const std::vector<std::string> untrained = classifier.untrained_categories();
  if (!untrained.empty()) {
    std::string list;
    for (const std::string& c : untrained) list += (list.empty() ? "" : ", ") + c;
    std::fprintf(stderr,
                 "warning: no training frame in a room of category %s: the classifier can never infer %s; "
                 "record a run through such rooms\n",
                 list.c_str(), untrained.size() == 1 ? "it" : "them");
  }
  return kExitOk;
}

void register_train_rooms(CLI::App& app, Runner& run) {
  auto o = std::make_shared<TrainRoomsOptions>();
  CLI::App* sub = app.add_subcommand("train-rooms",
                                     "Train the room-category classifier (k-NN over per-class detection "
                                     "counts, paper Sec. III-F) from logs with "
                                     "ground truth");
  sub->add_option("map", o->map, "The map whose rooms and categories label the frames")->required();
  sub->add_option("logs", o->logs, "Logs with detections and ground truth")->required();
  sub->add_option("-o,--output", o->output, "Classifier file (schemas/rooms-knn.schema.json)")->required();
  sub->add_option("-k", o->k, "Neighbours that vote (default 5)")->check(CLI::PositiveNumber);
  sub->add_option("--config", o->config, "localizer.json: its confidence thresholds decide what is counted");
  sub->add_option("--level", o->level, "Level id (default: the first)");
  sub->callback([o, &run] { run = [o] { return run_train_rooms(*o); }; });
}

}  // namespace

FLOORCUE_COMMAND(75, register_train_rooms);

}  // namespace floorcue::cli
