#include <algorithm>
#include <map>
#include <set>

#include "core/lint/lint_rule.hpp"
#include "core/lint/rules.hpp"

namespace floorcue::lint_rules_detail {

namespace {

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

FindingPlace object_place(size_t l, size_t o, const Object& obj) {
  return {static_cast<int>(l), std::nullopt, obj.id, object_pointer(l, o), obj.rect.normalized().center()};
}

FindingPlace room_place_of(size_t l, size_t r, const Room& room) {
  std::optional<Point2> at;
  if (!room.region.empty()) at = bounding_box(room.region).center();
  return {static_cast<int>(l), room.id, std::nullopt, room_pointer(l, r), at};
}

void check_references(const SemanticMap& map, FindingSink& sink) {
  for (size_t l = 0; l < map.levels.size(); ++l) {
    const Level& level = map.levels[l];
    for (size_t o = 0; o < level.objects.size(); ++o) {
      const Object& obj = level.objects[o];
      if (map.find_class(obj.class_name) != nullptr) continue;
      sink.add(rule::kUnknownClass,
               "object " + std::to_string(obj.id) + " has class " + quoted(obj.class_name) +
                   ", which the class list does not define",
               object_place(l, o, obj));
    }
    for (size_t r = 0; r < level.rooms.size(); ++r) {
      const Room& room = level.rooms[r];
      if (room.category.empty() || map.category_index(room.category) >= 0) continue;
      sink.add(rule::kUnknownCategory,
               "room " + std::to_string(room.id) + " has category " + quoted(room.category) +
                   ", which the category list does not define",
               room_place_of(l, r, room));
    }
  }
}

void check_duplicate_ids(const SemanticMap& map, FindingSink& sink) {
  std::map<int, std::pair<size_t, const Room*>> rooms;
  std::map<int, std::pair<size_t, const Object*>> objects;
  for (size_t l = 0; l < map.levels.size(); ++l) {
    const Level& level = map.levels[l];
    for (size_t r = 0; r < level.rooms.size(); ++r) {
      const Room& room = level.rooms[r];
      const auto [it, fresh] = rooms.emplace(room.id, std::pair{l, &room});
      if (fresh) continue;
      sink.add(rule::kDuplicateId,
               "room id " + std::to_string(room.id) + " is already used by another room (level " +
                   map.levels[it->second.first].id + ")",
               room_place_of(l, r, room));
    }
    for (size_t o = 0; o < level.objects.size(); ++o) {
      const Object& obj = level.objects[o];
      const auto [it, fresh] = objects.emplace(obj.id, std::pair{l, &obj});
      if (fresh) continue;
      sink.add(rule::kDuplicateId,
               "object id " + std::to_string(obj.id) + " is already used by another object (a " +
                   it->second.second->class_name + " on level " + map.levels[it->second.first].id + ")",
               object_place(l, o, obj));
    }
  }
}

void check_duplicate_names(const SemanticMap& map, FindingSink& sink) {
  std::set<std::string> seen;
  for (size_t k = 0; k < map.classes.size(); ++k) {
    if (seen.insert(map.classes[k].name).second) continue;
    sink.add(rule::kDuplicateName, "class " + quoted(map.classes[k].name) + " is defined twice",
             {std::nullopt, std::nullopt, std::nullopt, "/classes/" + std::to_string(k), std::nullopt});
  }
  seen.clear();
  for (size_t k = 0; k < map.categories.size(); ++k) {
    if (seen.insert(map.categories[k]).second) continue;
    sink.add(rule::kDuplicateName, "category " + quoted(map.categories[k]) + " is defined twice",
             {std::nullopt, std::nullopt, std::nullopt, "/categories/" + std::to_string(k), std::nullopt});
  }
  seen.clear();
  for (size_t l = 0; l < map.levels.size(); ++l) {
    if (seen.insert(map.levels[l].id).second) continue;
    sink.add(rule::kDuplicateName, "level id " + quoted(map.levels[l].id) + " is used twice",
             {static_cast<int>(l), std::nullopt, std::nullopt, level_pointer(l) + "/id", std::nullopt});
  }
}

void check_classes(const SemanticMap& map, const LintConfig& config, FindingSink& sink) {
  for (size_t k = 0; k < map.classes.size(); ++k) {
    const ObjectClass& c = map.classes[k];
    if (c.confidence_threshold) continue;
    sink.add(rule::kClassNoThreshold, "class " + quoted(c.name) + " has no confidence_threshold",
             {std::nullopt, std::nullopt, std::nullopt, "/classes/" + std::to_string(k), std::nullopt});
  }
  const auto& names = config.dynamic_classes;
  for (size_t l = 0; l < map.levels.size(); ++l) {
    const Level& level = map.levels[l];
    for (size_t o = 0; o < level.objects.size(); ++o) {
      const Object& obj = level.objects[o];
      const ObjectClass* c = map.find_class(obj.class_name);
      const bool dynamic = (c != nullptr && c->dynamic) ||
                           std::find(names.begin(), names.end(), obj.class_name) != names.end();
      if (!dynamic) continue;
      sink.add(rule::kDynamicClassObject,
               "object " + std::to_string(obj.id) + " is a " + obj.class_name +
                   ", a dynamic class: it moves, so it is no landmark (paper Sec. III-E)",
               object_place(l, o, obj));
    }
  }
}

}  // namespace

void check_model(const SemanticMap& map, const LintConfig& config, FindingSink& sink) {
  check_references(map, sink);
  check_duplicate_ids(map, sink);
  check_duplicate_names(map, sink);
  check_classes(map, config, sink);
}

std::string_view import_rule_of(const Diagnostic& w) {
  if (const LintRule* r = find_lint_rule(w.rule); r != nullptr && r->id.substr(0, 3) == "FC5") return r->id;
  // The importer (core/map/maphisto_import_map.cpp) tags every warning "IMPORT"; these two
  // kinds have rules of their own and are told apart by the wording of the message.
  const std::string& m = w.message;
  if (m.rfind("map block says ", 0) == 0 || m.rfind("map block has no ", 0) == 0)
    return rule::kImportMapBlockMismatch;
  if (m.find(" pixels of roomseg have value ") != std::string::npos) return rule::kImportUnusedRoomLabel;
  return rule::kImportWarning;
}

void report_import_warnings(const LintInputs& inputs, FindingSink& sink) {
  for (const Diagnostic& w : inputs.import_warnings) {
    const std::string_view id = import_rule_of(w);
    Diagnostic d = w;
    d.message = "import: " + w.message;
    sink.add_diagnostic(id, std::move(d));
  }
}

}  // namespace floorcue::lint_rules_detail
