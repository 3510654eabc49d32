#include "core/cad/cad_rooms.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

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
                const std::vector<CadLabel>& labels, double reach_m, Diagnostics& warnings) {
  const int reach_px = static_cast<int>(std::ceil(reach_m / grid.resolution_m_per_px()));
  std::map<int, std::vector<const CadLabel*>> by_room;
  for (const CadLabel& label : labels) {
    const std::string name = room_name_from_text(label.text);
    if (name.empty()) continue;
    const int v = segment_at(segments, grid, label.position_m, reach_px);
    const auto room = std::find_if(rooms.begin(), rooms.end(), [v](const Room& r) { return r.id == v; });
    if (v <= 0 || room == rooms.end()) {
      warnings.push_back({kRule, Severity::kWarning, "room label '" + name + "' lies in no room", {}, std::nullopt,
                          std::nullopt, std::nullopt, label.position_m.x(), label.position_m.y()});
      continue;
    }
    by_room[static_cast<int>(room - rooms.begin())].push_back(&label);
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

}  // namespace floorcue
