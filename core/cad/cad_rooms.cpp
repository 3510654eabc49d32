#include "core/cad/cad_rooms.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <regex>
#include <sstream>
#include <vector>

#include "core/cad/cad_import_steps.hpp"

namespace floorcue {

namespace {

using cad_steps::kRule;

// The segment value at `p`, or the nearest one within `reach_px` cells (Chebyshev rings).
int segment_at(const cv::Mat& segments, const OccupancyGrid& grid, const Point2& p, int reach_px) {
  const Eigen::Vector2i c = grid.world_to_cell(p);
  for (int r = 0; r <= reach_px; ++r) {
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        if (std::max(std::abs(dx), std::abs(dy)) != r) continue;
        const int col = c.x() + dx;
        const int row = c.y() + dy;
        if (!grid.contains(col, row)) continue;
        const int v = segments.at<int>(row, col);
        if (v > 0) return v;
      }
    }
  }
  return 0;
}

}  // namespace

void name_rooms(std::vector<Room>& rooms, const cv::Mat& segments, const OccupancyGrid& grid,
                const std::vector<CadLabel>& labels, double reach_m, Diagnostics& warnings,
                std::vector<CadRoomArea>* areas) {
  const int reach_px = static_cast<int>(std::ceil(reach_m / grid.resolution_m_per_px()));
  std::map<int, std::vector<const CadLabel*>> by_room;
  for (const CadLabel& label : labels) {
    const std::string name = room_name_from_text(label.text);
    if (name.empty() && !label.area_m2) continue;
    const int v = segment_at(segments, grid, label.position_m, reach_px);
    const auto room = std::find_if(rooms.begin(), rooms.end(), [v](const Room& r) { return r.id == v; });
    if (v <= 0 || room == rooms.end()) {
      warnings.push_back({kRule, Severity::kWarning,
                          "room label '" + (name.empty() ? label.area_text : name) + "' lies in no room", {},
                          std::nullopt, std::nullopt, std::nullopt, label.position_m.x(), label.position_m.y()});
      continue;
    }
    if (label.area_m2 && areas != nullptr &&
        std::none_of(areas->begin(), areas->end(), [&](const CadRoomArea& a) { return a.room_id == room->id; }))
      areas->push_back({room->id, *label.area_m2, label.area_text});
    if (!name.empty()) by_room[static_cast<int>(room - rooms.begin())].push_back(&label);
  }
  for (auto& [index, list] : by_room) {
    std::stable_sort(list.begin(), list.end(), [](const CadLabel* a, const CadLabel* b) {
      if (a->position_m.y() != b->position_m.y()) return a->position_m.y() > b->position_m.y();
      return a->position_m.x() < b->position_m.x();
    });
    Room& room = rooms[static_cast<size_t>(index)];
    for (const CadLabel* l : list) room.name += (room.name.empty() ? "" : " ") + room_name_from_text(l->text);
    if (list.size() > 1) {
      warnings.push_back({kRule, Severity::kInfo,
                          std::to_string(list.size()) + " labels in one room, joined: '" + room.name + "'",
                          {}, std::nullopt, room.id, std::nullopt, std::nullopt, std::nullopt});
    }
  }
}

std::string category_for_name(const std::string& name, const std::vector<std::string>& categories) {
  static const std::pair<const char*, const char*> kWords[] = {
      {"office", "office"},        {"corridor", "corridor"},   {"hallway", "corridor"},
      {"hall", "corridor"},        {"passage", "corridor"},    {"circulation", "corridor"},
      {"kitchen", "kitchen"},      {"pantry", "kitchen"},      {"break room", "kitchen"},
      {"reception", "reception"},  {"lobby", "reception"},     {"foyer", "reception"},
      {"entrance", "reception"},
  };
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  for (const auto& [word, category] : kWords) {
    if (lower.find(word) == std::string::npos) continue;
    if (std::find(categories.begin(), categories.end(), category) != categories.end()) return category;
  }
  return "";
}

std::string room_name_from_text(const std::string& text) {
  std::string out;
  bool space = false;
  for (const char ch : text) {
    if (std::isspace(static_cast<unsigned char>(ch))) {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += ch;
  }
  return out;
}

namespace {

constexpr double kSquareMetresPerSquareFoot = 0.09290304;

std::string lower_ascii(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim_space(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// "12,5" / "12.5" / "1 234" -> 12.5 / 1234; a comma is a decimal comma unless a point follows.
double parse_decimal(std::string digits) {
  std::string out;
  const bool has_point = digits.find('.') != std::string::npos;
  for (const char c : digits) {
    if (c == ',') {
      if (!has_point) out += '.';
    } else if (c != ' ' && c != '\'') {
      out += c;
    }
  }
  return std::strtod(out.c_str(), nullptr);
}

}  // namespace

CadLabelText read_label_text(const std::string& text) {
  // A number, then (for areas) a unit of area; (?:...) keeps the groups few.
  static const std::regex number_only(R"(^[+\-]?\d+(?:[.,' ]\d+)*\s*(?:mm|cm|m)?$)");
  static const std::regex area(
      R"(^(?:(?:a|area|fl(?:ä|ae)che|areal|nfl)\s*[=:]?\s*)?(\d+(?:[.,' ]\d+)*)\s*)"
      R"((m2|m²|m\^2|qm|sqm|sq\.? ?m\.?|ft2|ft²|ft\^2|sq\.? ?ft\.?|sf)$)");
  CadLabelText out;
  bool has_name = false;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const std::string l = lower_ascii(trim_space(line));
    if (l.empty()) continue;
    std::smatch m;
    if (std::regex_match(l, m, area)) {
      if (!out.area_m2) {
        const double value = parse_decimal(m[1].str());
        const std::string unit = m[2].str();
        const bool feet = unit.find("ft") != std::string::npos || unit == "sf";
        out.area_m2 = feet ? value * kSquareMetresPerSquareFoot : value;
        out.area_text = trim_space(line);
      }
      continue;
    }
    // A number on its own names nothing ("104", "4000"); with a name it is part of it ("Office\P1").
    has_name = has_name || !std::regex_match(l, number_only);
    out.name += (out.name.empty() ? "" : "\n") + trim_space(line);
  }
  if (!has_name) out.name.clear();
  return out;
}

}  // namespace floorcue
