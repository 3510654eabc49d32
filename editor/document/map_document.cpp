#include "editor/document/map_document.hpp"

#include <algorithm>
#include <utility>

#include "core/common/error.hpp"
#include "core/map/native_format.hpp"

namespace floorcue::editor {

MapDocument::MapDocument(SemanticMap map, QObject* parent) : QObject(parent), map_(std::move(map)) {
  if (map_.levels.empty()) throw Error("the map has no level", {map_.path.string()});
  connect(&undo_stack_, &QUndoStack::cleanChanged, this,
          [this](bool clean) { emit modifiedChanged(!clean); });
}

void MapDocument::set_level_index(int index) {
  if (index == level_index_ || index < 0 || index >= static_cast<int>(map_.levels.size())) return;
  level_index_ = index;
  selected_objects_.clear();
  selected_room_ = -1;
  selected_sign_ = -1;
  emit levelChanged(index);
  emit selectionChanged();
}

void MapDocument::mark_saved(const std::filesystem::path& path, DiskFingerprint fingerprint) {
  const bool moved = path != map_.path;
  map_.path = path;
  fingerprint_ = std::move(fingerprint);
  undo_stack_.setClean();
  if (moved) emit pathChanged();
}

void MapDocument::mark_unsaved_content() {
  undo_stack_.resetClean();
  emit modifiedChanged(true);
}

void MapDocument::rebase_image_paths(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  const fs::path new_dir = fs::absolute(dir).lexically_normal();
  for (Level& level : map_.levels) {
    const fs::path image = fs::absolute(map_.base_dir() / level.floor_plan.image).lexically_normal();
    const fs::path relative = image.lexically_relative(new_dir);
    level.floor_plan.image = relative.empty() ? image.string() : relative.generic_string();
    level.floor_plan.params.image = level.floor_plan.image;
  }
}

void MapDocument::save(const std::filesystem::path& path) {
  const SemanticMap before = map_;
  try {
    const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
    rebase_image_paths(dir);
    save_semantic_map(map_, path);
  } catch (...) {
    map_ = before;
    throw;
  }
  // save_semantic_map wrote exactly the canonical text: fingerprint that, not a re-read.
  mark_saved(path, fingerprint_bytes(path, to_canonical_text(map_)));
}

MapDocument::~MapDocument() {
  blockSignals(true);
  undo_stack_.disconnect(this);
}

Level& MapDocument::level_mut(int index) {
  if (index < 0 || index >= static_cast<int>(map_.levels.size())) {
    throw Error("no level " + std::to_string(index));
  }
  return map_.levels[static_cast<size_t>(index)];
}

Object& MapDocument::object_mut(int level, int id) {
  Object* o = level_mut(level).find_object(id);
  if (o == nullptr) throw Error("no object " + std::to_string(id));
  return *o;
}

Room& MapDocument::room_mut(int level, int id) {
  Room* r = level_mut(level).find_room(id);
  if (r == nullptr) throw Error("no room " + std::to_string(id));
  return *r;
}

Sign& MapDocument::sign_mut(int level, int id) {
  Sign* s = level_mut(level).find_sign(id);
  if (s == nullptr) throw Error("no sign " + std::to_string(id));
  return *s;
}

void MapDocument::insert_object(int level, const Object& object) {
  std::vector<Object>& objects = level_mut(level).objects;
  // Keep id order, so the list and the file agree.
  const auto at = std::upper_bound(objects.begin(), objects.end(), object.id,
                                   [](int id, const Object& o) { return id < o.id; });
  objects.insert(at, object);
  emit objectAdded(level, object.id);
}

Object MapDocument::take_object(int level, int id) {
  std::vector<Object>& objects = level_mut(level).objects;
  const auto it = std::find_if(objects.begin(), objects.end(), [id](const Object& o) { return o.id == id; });
  if (it == objects.end()) throw Error("no object " + std::to_string(id));
  Object taken = *it;
  objects.erase(it);
  if (level == level_index_ && selected_objects_.erase(id) > 0) emit selectionChanged();
  emit objectRemoved(level, id);
  return taken;
}

void MapDocument::set_object_rect(int level, int id, const Rect& rect) {
  object_mut(level, id).rect = rect;
  emit objectChanged(level, id);
}

void MapDocument::set_object_class(int level, int id, const std::string& class_name) {
  object_mut(level, id).class_name = class_name;
  emit objectChanged(level, id);
}

void MapDocument::set_room_name(int level, int id, const std::string& name) {
  room_mut(level, id).name = name;
  emit roomChanged(level, id);
}

void MapDocument::set_room_category(int level, int id, const std::string& category) {
  room_mut(level, id).category = category;
  emit roomChanged(level, id);
}

void MapDocument::set_room_region(int level, int id, const Polygon& region) {
  room_mut(level, id).region = region;
  emit roomChanged(level, id);
}

void MapDocument::set_rooms(int level, std::vector<Room> rooms) {
  level_mut(level).rooms = std::move(rooms);
  if (level == level_index_ && selected_room_ >= 0 && level_mut(level).find_room(selected_room_) == nullptr) {
    selected_room_ = -1;
    emit selectionChanged();
  }
  emit roomsReset(level);
}

void MapDocument::set_categories(std::vector<std::string> categories) {
  map_.categories = std::move(categories);
  emit categoriesChanged();
}

void MapDocument::set_class_lidar_obstacle(const std::string& class_name, bool lidar_obstacle) {
  ObjectClass* c = map_.find_class(class_name);
  if (c == nullptr) return;
  c->lidar_obstacle = lidar_obstacle;
  emit classChanged(class_name);
}

void MapDocument::insert_sign(int level, const Sign& sign) {
  std::vector<Sign>& signs = level_mut(level).signs;
  // Id order, as objects keep it.
  const auto at =
      std::upper_bound(signs.begin(), signs.end(), sign.id, [](int id, const Sign& s) { return id < s.id; });
  signs.insert(at, sign);
  emit signAdded(level, sign.id);
}

Sign MapDocument::take_sign(int level, int id) {
  std::vector<Sign>& signs = level_mut(level).signs;
  const auto it = std::find_if(signs.begin(), signs.end(), [id](const Sign& s) { return s.id == id; });
  if (it == signs.end()) throw Error("no sign " + std::to_string(id));
  Sign taken = *it;
  signs.erase(it);
  if (level == level_index_ && selected_sign_ == id) {
    selected_sign_ = -1;
    emit selectionChanged();
  }
  emit signRemoved(level, id);
  return taken;
}

void MapDocument::set_sign(int level, const Sign& sign) {
  sign_mut(level, sign.id) = sign;
  emit signChanged(level, sign.id);
}

void MapDocument::set_selected_objects(std::set<int> ids) {
  std::erase_if(ids, [this](int id) { return level().find_object(id) == nullptr; });
  if (ids == selected_objects_ && selected_sign_ < 0) return;
  selected_objects_ = std::move(ids);
  selected_sign_ = -1;
  emit selectionChanged();
}

void MapDocument::set_selected_room(int id) {
  if (id >= 0 && level().find_room(id) == nullptr) id = -1;
  if (id == selected_room_) return;
  selected_room_ = id;
  emit selectionChanged();
}

void MapDocument::set_selected_sign(int id) {
  if (id >= 0 && level().find_sign(id) == nullptr) id = -1;
  if (id == selected_sign_ && selected_objects_.empty()) return;
  selected_sign_ = id;
  selected_objects_.clear();
  emit selectionChanged();
}

}  // namespace floorcue::editor
