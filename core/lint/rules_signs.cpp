#include <cmath>
#include <cstdio>
#include <map>

#include "core/lint/lint_rule.hpp"
#include "core/lint/rules.hpp"
#include "core/signs/sign_reading.hpp"
#include "core/signs/text_match.hpp"

namespace floorcue::lint_rules_detail {

namespace {

std::string sign_pointer(size_t level, size_t sign) {
  return level_pointer(level) + "/signs/" + std::to_string(sign);
}

FindingPlace sign_place(const LevelContext& level, size_t s) {
  const Sign& sign = level.level().signs[s];
  std::optional<int> room;
  if (level.level().find_room(sign.room_id) != nullptr) room = sign.room_id;
  return {level.index(), room, std::nullopt, sign_pointer(static_cast<size_t>(level.index()), s), sign.position};
}

std::string sign_label(const Level& level, const Sign& sign) {
  const std::string text = level.sign_text(sign);
  return "sign " + std::to_string(sign.id) + (text.empty() ? "" : " (\"" + text + "\")");
}

// The room a sign stands for: the one it names, else the room its front lies in (-1: none).
int sign_room(const Level& level, const Sign& sign) {
  if (level.find_room(sign.room_id) != nullptr) return sign.room_id;
  const std::vector<int> at = level.rooms_at(sign_front(sign, level.floor_plan.grid.resolution_m_per_px()));
  return at.empty() ? -1 : at.front();
}

bool occupied_at(const OccupancyGrid& grid, const Point2& p) {
  const Eigen::Vector2i c = grid.world_to_cell(p);
  return grid.contains(c.x(), c.y()) && grid.state(c.x(), c.y()) == CellState::kOccupied;
}

}  // namespace

void check_signs(LevelContext& level, FindingSink& sink) {
  const Level& lv = level.level();
  if (lv.signs.empty()) return;
  // FC705, and the texts for FC701 (folded: what a recogniser cannot tell apart, is the same).
  std::map<std::string, std::vector<size_t>> by_text;
  for (size_t s = 0; s < lv.signs.size(); ++s) {
    const std::string text = lv.sign_text(lv.signs[s]);
    if (text.empty()) {
      const Room* room = lv.find_room(lv.signs[s].room_id);
      sink.add(rule::kSignWithoutText,
               "sign " + std::to_string(lv.signs[s].id) + " has no text and " +
                   (lv.signs[s].room_id < 0 ? std::string("names no room")
                    : room == nullptr       ? "names room " + std::to_string(lv.signs[s].room_id) + ", which does not exist"
                                            : room_label(*room) + ", which it names, has no name"),
               sign_place(level, s));
      continue;
    }
    by_text[fold_text(text)].push_back(s);
  }
  for (const auto& [folded, signs] : by_text) {
    for (size_t i = 1; i < signs.size(); ++i) {
      const Sign& first = lv.signs[signs[0]];
      const Sign& other = lv.signs[signs[i]];
      const int room_a = sign_room(lv, first);
      const int room_b = sign_room(lv, other);
      if (room_a == room_b) continue;  // two doors of one room
      const bool same = lv.sign_text(first) == lv.sign_text(other);
      sink.add(rule::kSignSameText,
               sign_label(lv, first) + " and " + sign_label(lv, other) +
                   (same ? " read the same" : " read alike to text recognition (case, spaces, 0/O, 1/l/I, 5/S)") +
                   " but stand for different rooms (" + (room_a < 0 ? "none" : "room " + std::to_string(room_a)) +
                   ", " + (room_b < 0 ? "none" : "room " + std::to_string(room_b)) +
                   "): a reading of it cannot tell them apart",
               sign_place(level, signs[i]));
    }
  }
  // FC702: named rooms without a sign (corridors excepted).
  for (size_t r = 0; r < lv.rooms.size(); ++r) {
    const Room& room = lv.rooms[r];
    if (room.name.empty() || room.category == "corridor") continue;
    const bool has = std::any_of(lv.signs.begin(), lv.signs.end(), [&](const Sign& s) { return s.room_id == room.id; });
    if (!has) {
      sink.add(rule::kRoomWithoutSign,
               room_label(room) + " has no sign (this level has " + std::to_string(lv.signs.size()) +
                   "); place one with `floorcue signs place` or in the editor",
               room_place(level, r));
    }
  }
  if (!level.has_grid()) return;
  const OccupancyGrid& grid = level.grid();
  const double res = grid.resolution_m_per_px();
  const SignReadingConfig reading;
  for (size_t s = 0; s < lv.signs.size(); ++s) {
    const Sign& sign = lv.signs[s];
    const Point2 facing(std::cos(sign.facing_rad), std::sin(sign.facing_rad));
    const Eigen::Vector2i front = grid.world_to_cell(sign_front(sign, res));
    const bool wall_behind = occupied_at(grid, sign.position - 0.5 * res * facing) ||
                             occupied_at(grid, sign.position - 1.5 * res * facing);
    const bool free_in_front = grid.is_free(front.x(), front.y());
    if (!wall_behind || !free_in_front) {
      sink.add(rule::kSignNotOnWall,
               sign_label(lv, sign) + (wall_behind ? " faces into its wall" : " has no wall behind it") +
                   "; move it onto a wall's face, facing the free side",
               sign_place(level, s));
      continue;
    }
    if (readable_cells(grid, sign, reading).empty()) {
      char buf[96];
      std::snprintf(buf, sizeof buf,
                    " can be read from no free cell (%.1f to %.1f m away, within %.0f degrees of its facing)",
                    reading.min_range_m, reading.max_range_m, reading.max_angle_rad * 180.0 / 3.141592653589793);
      sink.add(rule::kSignUnreadable, sign_label(lv, sign) + buf, sign_place(level, s));
    }
  }
}

}  // namespace floorcue::lint_rules_detail
