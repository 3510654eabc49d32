#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string_view>

#include "core/lint/ambiguity.hpp"
#include "core/lint/lint_rule.hpp"
#include "core/lint/rules.hpp"
#include "core/signs/text_match.hpp"

namespace floorcue::lint_rules_detail {

namespace {

// Signs take part in the content test as objects whose class is this and their folded text.
constexpr std::string_view kSignPrefix = "\x01sign:";

bool is_sign(const PlacedObject& o) { return std::string_view(o.class_name).starts_with(kSignPrefix); }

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
  // A sign is a cue of the room it names (a door sign is read on the way in) and otherwise of
  // the rooms its front faces; its "class" is its text, so signs that read alike match.
  for (const Sign& sign : lv.signs) {
    const std::string text = lv.sign_text(sign);
    if (text.empty()) continue;
    std::vector<int> owners;
    for (size_t r = 0; r < lv.rooms.size(); ++r) {
      if (lv.rooms[r].id == sign.room_id) owners.push_back(static_cast<int>(r));
    }
    const Point2 p = sign.position;
    if (owners.empty()) owners = level.rooms_facing({p.x() - 0.05, p.y() - 0.05, p.x() + 0.05, p.y() + 0.05},
                                                    config.room_margin_m);
    for (const int room : owners) {
      RoomContent& rc = rooms[static_cast<size_t>(room)];
      const Point2 q = p - rc.shape.centroid_m;
      rc.objects.push_back({sign.id,
                            std::string(kSignPrefix) + fold_text(text),
                            {q + Point2(-0.05, -0.05), q + Point2(0.05, -0.05), q + Point2(0.05, 0.05),
                             q + Point2(-0.05, 0.05)}});
    }
  }
  return rooms;
}

std::string tolerance(double m);

std::string content_text(const std::vector<PlacedObject>& objects, double tolerance_m) {
  if (objects.empty()) return "none of them contains an object";
  std::map<std::string, int> counts;
  for (const PlacedObject& o : objects) ++counts[is_sign(o) ? std::string("sign") : o.class_name];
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
    // The signs of the group's rooms, which read alike (or the content would differ).
    std::string signs;
    for (const int r : group) {
      for (const PlacedObject& o : rooms[static_cast<size_t>(r)].objects) {
        const Sign* s = is_sign(o) ? level.level().find_sign(o.object_id) : nullptr;
        if (s == nullptr) continue;
        signs += (signs.empty() ? "" : ", ") + std::to_string(s->id) + " (\"" + level.level().sign_text(*s) + "\")";
      }
    }
    std::string message =
        names + " look the same to the localizer: congruent free space (walls within " +
        tolerance(ac.geometry_tolerance_m) + ") and " +
        content_text(rooms[static_cast<size_t>(group[0])].objects, ac.semantic_tolerance_m) +
        ". To tell them apart, add " +
        (classes.empty() ? "an object of a distinct class"
                         : "an object of a class none of them has (" + classes + ")") +
        " to " + others + ", or place objects so that the layouts differ by more than " +
        tolerance(ac.semantic_tolerance_m);
    if (!signs.empty()) {
      message += "; their signs " + signs + " read alike to text recognition: give the rooms distinct names";
    }
    sink.add(rule::kAmbiguousRooms, std::move(message), room_place(level, static_cast<size_t>(group[0])));
  }
}

}  // namespace floorcue::lint_rules_detail
