#pragma once

#include <optional>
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
  std::string text;  // the name ("" for a label that only states an area)
  Point2 position_m = Point2::Zero();
  std::optional<double> area_m2;  // the area it states (read_label_text)
  std::string area_text;          // as written
};

// What name_rooms found for a room besides its name: the area its label states.
struct CadRoomArea {
  int room_id = 0;
  double area_m2 = 0.0;
  std::string text;
};

// Names the rooms (`segments`: CV_32S, the room id of every cell, 0 = none) from the labels whose position lies in it (or within
// `reach_m` of it, for labels placed on a wall line); several labels are joined in reading order
// (top to bottom, then left to right). Labels in no room and rooms with several labels are reported.
// Labels that state an area give the room that area (`areas`, the first one a room has).
void name_rooms(std::vector<Room>& rooms, const cv::Mat& segments, const OccupancyGrid& grid,
                const std::vector<CadLabel>& labels, double reach_m, Diagnostics& warnings,
                std::vector<CadRoomArea>* areas = nullptr);

// The category a room name suggests: office, corridor (hall, hallway, passage...), kitchen
// (kitchenette, pantry, break room...), reception (lobby, foyer, entrance), when the map lists it;
// "" otherwise.
[[nodiscard]] std::string category_for_name(const std::string& name, const std::vector<std::string>& categories);

// Label text as a room name: lines and runs of white space become one space, trimmed.
[[nodiscard]] std::string room_name_from_text(const std::string& text);

// What the text of a drawing's label says (docs/cad-import.md, "Rooms"). Plans put more than
// names in their rooms: the area ("60 m2", "12,5 m²"), a room number ("104"), dimensions
// ("4000", "3,20"). Only names name rooms; areas are kept as a room property.

struct CadLabelText {
  std::string name;                // the lines that are not an area, joined; "" when they are only numbers
  std::optional<double> area_m2;   // the first line that states an area, in square metres
  std::string area_text;           // that line as written
};

// Reads label text line by line ('\n' separates lines): a line that is a number with an area
// unit (m2, m², qm, sqm, sq m, m^2; ft2, ft², sq ft, sf), optionally after "A", "Area", "Fläche",
// "Areal" and '=' or ':', is an area; the other lines are the name, unless they are all numbers
// with an optional unit of length (mm, cm, m): a room number or a dimension names nothing. Decimal
// commas are read.
[[nodiscard]] CadLabelText read_label_text(const std::string& text);

}  // namespace floorcue
