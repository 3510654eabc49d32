#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/diagnostic.hpp"
#include "core/map/occupancy_grid.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue {

// Naming the rooms of a drawing from its labels (docs/cad-import.md, "Rooms").

// A label of the drawing (TEXT / MTEXT on a label layer), in map metres.
struct CadLabel {
  std::string text;
  Point2 position_m = Point2::Zero();
};

// Names the rooms (`segments`: CV_32S, the room id of every cell, 0 = none) from the labels whose position lies in it (or within
// `reach_m` of it, for labels placed on a wall line); several labels are joined in reading order
// (top to bottom, then left to right). Labels in no room and rooms with several labels are reported.
void name_rooms(std::vector<Room>& rooms, const cv::Mat& segments, const OccupancyGrid& grid,
                const std::vector<CadLabel>& labels, double reach_m, Diagnostics& warnings);

// The category a room name suggests: office, corridor (hall, hallway, passage...), kitchen
// (kitchenette, pantry, break room...), reception (lobby, foyer, entrance), when the map lists it;
// "" otherwise.
[[nodiscard]] std::string category_for_name(const std::string& name, const std::vector<std::string>& categories);

// Label text as a room name: lines and runs of white space become one space, trimmed.
[[nodiscard]] std::string room_name_from_text(const std::string& text);

}  // namespace floorcue
