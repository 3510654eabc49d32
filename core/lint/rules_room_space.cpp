#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include <opencv2/imgproc.hpp>

#include "core/lint/lint_rule.hpp"
#include "core/lint/rules.hpp"

namespace floorcue::lint_rules_detail {

namespace {

std::string area_text(double m2) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f m^2", m2);
  return buf;
}

int free_cells(const std::vector<CellSpan>& spans, const cv::Mat& free) {
  int n = 0;
  for (const CellSpan& s : spans) {
    const auto* row = free.ptr<uint8_t>(s.row);
    for (int c = s.col_begin; c < s.col_end; ++c) n += row[c];
  }
  return n;
}

void check_free_space(LevelContext& level, FindingSink& sink) {
  const RoomCover& cover = level.rooms();
  const std::vector<Room>& rooms = level.level().rooms;
  for (size_t r = 0; r < rooms.size(); ++r) {
    if (rooms[r].region.size() < 3) continue;  // FC301
    if (free_cells(cover.spans[r], level.free_mask()) > 0) continue;
    sink.add(rule::kRoomNoFreeSpace,
             room_label(rooms[r]) + (cover.spans[r].empty() ? " covers no cell of the floor plan"
                                                            : " covers no free cell of the floor plan"),
             room_place(level, r));
  }
}

void check_overlaps(LevelContext& level, const LintConfig& config, FindingSink& sink) {
  const double cell_m2 = level.grid().resolution_m_per_px() * level.grid().resolution_m_per_px();
  const std::vector<Room>& rooms = level.level().rooms;
  for (const auto& [pair, cells] : level.rooms().overlap_cells) {
    const double area = cells * cell_m2;
    if (area <= config.room_overlap_tolerance_m2) continue;
    const auto [a, b] = pair;
    sink.add(rule::kRoomsOverlap,
             room_label(rooms[static_cast<size_t>(a)]) + " and " + room_label(rooms[static_cast<size_t>(b)]) +
                 " overlap by " + area_text(area),
             room_place(level, static_cast<size_t>(b)));
  }
}

void check_uncovered(LevelContext& level, const LintConfig& config, FindingSink& sink) {
  const double cell_m2 = level.grid().resolution_m_per_px() * level.grid().resolution_m_per_px();
  cv::Mat uncovered = level.free_mask() & (level.rooms().first_room == 0);
  cv::Mat labels;
  cv::Mat stats;
  cv::Mat centroids;
  const int n = cv::connectedComponentsWithStats(uncovered, labels, stats, centroids, 8, CV_32S);
  std::vector<std::pair<int, int>> big;  // (cells, label)
  for (int k = 1; k < n; ++k) {
    const int cells = stats.at<int>(k, cv::CC_STAT_AREA);
    if (cells * cell_m2 >= config.uncovered_free_min_area_m2) big.emplace_back(cells, k);
  }
  std::sort(big.rbegin(), big.rend());
  for (const auto& [cells, k] : big) {
    // A cell of the component itself (its centroid may lie outside a non-convex area).
    const int c0 = stats.at<int>(k, cv::CC_STAT_LEFT);
    const int r0 = stats.at<int>(k, cv::CC_STAT_TOP);
    const auto cx = static_cast<int>(centroids.at<double>(k, 0));
    const auto cy = static_cast<int>(centroids.at<double>(k, 1));
    cv::Point at(c0, r0);
    if (labels.at<int>(cy, cx) == k) at = {cx, cy};
    for (int c = c0; at == cv::Point(c0, r0) && c < c0 + stats.at<int>(k, cv::CC_STAT_WIDTH); ++c) {
      if (labels.at<int>(r0, c) == k) at = {c, r0};
    }
    const Point2 p = level.grid().cell_center(at.x, at.y);
    char where[64];
    std::snprintf(where, sizeof where, " around (%.2f, %.2f)", p.x(), p.y());
    sink.add(
        rule::kFreeSpaceOutsideRooms,
        area_text(cells * cell_m2) + " of free space" + where + " lies in no room",
        {level.index(), std::nullopt, std::nullopt, level_pointer(static_cast<size_t>(level.index())), p});
  }
}

void check_reachable(LevelContext& level, FindingSink& sink) {
  const std::vector<Room>& rooms = level.level().rooms;
  const std::vector<RoomReach> reach = room_reach(level, level.fits_mask(), false);
  for (size_t r = 0; r < rooms.size(); ++r) {
    if (reach[r] == RoomReach::kNoSpace) {
      sink.add(rule::kRoomUnreachable, "the robot fits nowhere in " + room_label(rooms[r]),
               room_place(level, r));
    } else if (reach[r] == RoomReach::kIsolated) {
      sink.add(rule::kRoomUnreachable,
               room_label(rooms[r]) + " has no door gap wide enough for the robot to reach any other room",
               room_place(level, r));
    }
  }
}

}  // namespace

std::vector<RoomReach> room_reach(LevelContext& level, const cv::Mat& fits, bool largest_part_only) {
  const RoomCover& cover = level.rooms();
  const std::vector<Room>& rooms = level.level().rooms;
  cv::Mat components;
  cv::connectedComponents(fits, components, 8, CV_32S);
  std::vector<std::map<int, int>> parts(rooms.size());  // components inside each room: cells
  std::map<int, std::set<size_t>> rooms_of;             // rooms each component reaches
  for (size_t r = 0; r < rooms.size(); ++r) {
    for (const CellSpan& s : cover.spans[r]) {
      const int* row = components.ptr<int>(s.row);
      for (int c = s.col_begin; c < s.col_end; ++c) {
        if (row[c] == 0) continue;
        ++parts[r][row[c]];
        rooms_of[row[c]].insert(r);
      }
    }
  }
  const auto with_space = std::count_if(parts.begin(), parts.end(), [](const auto& p) { return !p.empty(); });
  std::vector<RoomReach> out(rooms.size(), RoomReach::kNotChecked);
  for (size_t r = 0; r < rooms.size(); ++r) {
    if (rooms[r].region.size() < 3 || cover.spans[r].empty()) continue;
    if (parts[r].empty()) {
      out[r] = RoomReach::kNoSpace;
      continue;
    }
    if (with_space < 2) continue;
    const auto largest = std::max_element(parts[r].begin(), parts[r].end(),
                                          [](const auto& a, const auto& b) { return a.second < b.second; });
    const bool linked = largest_part_only ? rooms_of[largest->first].size() > 1
                                          : std::any_of(parts[r].begin(), parts[r].end(), [&](const auto& p) {
                                              return rooms_of[p.first].size() > 1;
                                            });
    out[r] = linked ? RoomReach::kLinked : RoomReach::kIsolated;
  }
  return out;
}

void check_room_space(LevelContext& level, const LintConfig& config, FindingSink& sink) {
  if (!level.has_grid()) return;
  if (sink.enabled(rule::kRoomNoFreeSpace)) check_free_space(level, sink);
  if (sink.enabled(rule::kRoomsOverlap)) check_overlaps(level, config, sink);
  if (sink.enabled(rule::kFreeSpaceOutsideRooms)) check_uncovered(level, config, sink);
  if (sink.enabled(rule::kRoomUnreachable)) check_reachable(level, sink);
}

void check_object_rooms(const SemanticMap& /*map*/, LevelContext& level, const LintConfig& config,
                        FindingSink& sink) {
  if (!level.has_grid()) return;
  const bool outside_on = sink.enabled(rule::kObjectOutsideRooms);
  const bool several_on = sink.enabled(rule::kObjectInSeveralRooms);
  const auto& straddle = config.straddling_classes;
  const std::vector<Object>& objects = level.level().objects;
  for (size_t o = 0; o < objects.size(); ++o) {
    const Object& obj = objects[o];
    const Rect n = obj.rect.normalized();
    if (!std::isfinite(n.x_min_m + n.x_max_m + n.y_min_m + n.y_max_m) || !n.intersects(level.grid().bounds()))
      continue;
    const FindingPlace place{level.index(), std::nullopt, obj.id,
                             object_pointer(static_cast<size_t>(level.index()), o), n.center()};
    const std::string who = "object " + std::to_string(obj.id) + " (" + obj.class_name + ")";
    if (outside_on && level.rooms_in(level.cells_touching(n, config.room_margin_m)).empty()) {
      sink.add(rule::kObjectOutsideRooms, who + " lies in no room", place);
      continue;
    }
    if (!several_on || std::find(straddle.begin(), straddle.end(), obj.class_name) != straddle.end())
      continue;
    const CellBox box = level.cells_touching(n);
    const double min_cells = std::max(1.0, config.multi_room_min_share * box.count());
    std::string names;
    int holding = 0;
    for (const auto& [room, cells] : level.rooms_in(box)) {
      if (cells < min_cells) continue;
      names += (holding++ > 0 ? ", " : "") + room_label(level.level().rooms[static_cast<size_t>(room)]);
    }
    if (holding >= 2) sink.add(rule::kObjectInSeveralRooms, who + " overlaps " + names, place);
  }
}

}  // namespace floorcue::lint_rules_detail
