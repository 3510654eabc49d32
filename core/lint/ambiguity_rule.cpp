#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "core/lint/ambiguity.hpp"
#include "core/lint/lint_rule.hpp"
#include "core/lint/rules.hpp"

namespace floorcue::lint_rules_detail {

namespace {

bool is_static(const SemanticMap& map, const LintConfig& config, const std::string& class_name) {
  const ObjectClass* c = map.find_class(class_name);
  if (c != nullptr && c->dynamic) return false;
  const auto& names = config.dynamic_classes;
  return std::find(names.begin(), names.end(), class_name) == names.end();
}

std::vector<RoomContent> room_contents(const SemanticMap& map, LevelContext& level,
                                       const LintConfig& config) {
  const Level& lv = level.level();
  const RoomCover& cover = level.rooms();
  std::vector<RoomContent> rooms(lv.rooms.size());
  for (size_t r = 0; r < lv.rooms.size(); ++r) {
    rooms[r].shape = make_room_shape(static_cast<int>(r), cover.spans[r], level.free_mask(), level.grid(),
                                     config.ambiguity.geometry_tolerance_m);
  }
  for (const Object& obj : lv.objects) {
    const Rect n = obj.rect.normalized();
    if (!std::isfinite(n.x_min_m + n.y_min_m + n.x_max_m + n.y_max_m) ||
        !is_static(map, config, obj.class_name)) {
      continue;
    }
    for (const int room : level.rooms_facing(n, config.room_margin_m)) {
      RoomContent& rc = rooms[static_cast<size_t>(room)];
      const Point2 c = rc.shape.centroid_m;
      rc.objects.push_back({obj.id,
                            obj.class_name,
                            {Point2(n.x_min_m, n.y_min_m) - c, Point2(n.x_max_m, n.y_min_m) - c,
                             Point2(n.x_max_m, n.y_max_m) - c, Point2(n.x_min_m, n.y_max_m) - c}});
    }
  }
  return rooms;
}

std::string tolerance(double m);

std::string content_text(const std::vector<PlacedObject>& objects, double tolerance_m) {
  if (objects.empty()) return "none of them contains an object";
  std::map<std::string, int> counts;
  for (const PlacedObject& o : objects) ++counts[o.class_name];
  std::string out = "each holds ";
  size_t i = 0;
  for (const auto& [name, n] : counts) {
    out += (i++ == 0 ? "" : ", ") + std::to_string(n) + " " + name;
  }
  return out + " in the same layout (within " + tolerance(tolerance_m) + ")";
}

// Static classes with a threshold that none of the group's rooms holds, the ones the map
// already uses first (the detector knows them), at most three.
std::string tie_breakers(const SemanticMap& map, const LintConfig& config, const std::vector<int>& group,
                         const std::vector<RoomContent>& rooms) {
  std::set<std::string> present;
  for (int r : group) {
    for (const PlacedObject& o : rooms[static_cast<size_t>(r)].objects) present.insert(o.class_name);
  }
  std::map<std::string, int> used;
  for (const Level& l : map.levels) {
    for (const Object& o : l.objects) ++used[o.class_name];
  }
  std::vector<std::pair<int, std::string>> candidates;
  for (const ObjectClass& c : map.classes) {
    if (present.count(c.name) != 0 || !c.confidence_threshold || !is_static(map, config, c.name)) continue;
    candidates.emplace_back(-used[c.name], c.name);
  }
  std::sort(candidates.begin(), candidates.end());
  std::string out;
  for (size_t i = 0; i < candidates.size() && i < 3; ++i) out += (i == 0 ? "" : ", ") + candidates[i].second;
  return out;
}

std::string tolerance(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f m", m);
  return buf;
}

}  // namespace

void check_ambiguity(const SemanticMap& map, LevelContext& level, const LintConfig& config,
                     FindingSink& sink) {
  if (!level.has_grid() || level.level().rooms.size() < 2 || !sink.enabled(rule::kAmbiguousRooms)) return;
  const std::vector<RoomContent> rooms = room_contents(map, level, config);
  const auto& ac = config.ambiguity;
  for (const std::vector<int>& group : ambiguous_groups(rooms, ac)) {
    std::string names;
    for (size_t i = 0; i < group.size(); ++i) {
      names += (i == 0 ? "" : (i + 1 == group.size() ? " and " : ", ")) +
               room_label(level.level().rooms[static_cast<size_t>(group[i])]);
    }
    const std::string classes = tie_breakers(map, config, group, rooms);
    const std::string others = group.size() == 2 ? "one of them" : "all but one of them";
    std::string message =
        names + " look the same to the localizer: congruent free space (walls within " +
        tolerance(ac.geometry_tolerance_m) + ") and " +
        content_text(rooms[static_cast<size_t>(group[0])].objects, ac.semantic_tolerance_m) +
        ". To tell them apart, add " +
        (classes.empty() ? "an object of a distinct class"
                         : "an object of a class none of them has (" + classes + ")") +
        " to " + others + ", or place objects so that the layouts differ by more than " +
        tolerance(ac.semantic_tolerance_m);
    sink.add(rule::kAmbiguousRooms, std::move(message), room_place(level, static_cast<size_t>(group[0])));
  }
}

}  // namespace floorcue::lint_rules_detail
