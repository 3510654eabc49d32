#pragma once

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <QObject>
#include <QUndoStack>

#include "core/map/semantic_map.hpp"
#include "editor/document/disk_fingerprint.hpp"

namespace floorcue::editor {

// The open map (Tiled's MapDocument): it owns the SemanticMap and its undo stack, and it is
// the only thing that changes the model. Every change emits one typed signal that the views
// react to. The mutators are called by the QUndoCommands in editor/commands/ only; user
// actions push a command instead of calling them directly.
//
// Elements are addressed by (level index, stable id), never by position in a vector.
class MapDocument : public QObject {
  Q_OBJECT

 public:
  explicit MapDocument(SemanticMap map, QObject* parent = nullptr);
  // Says nothing while it goes: QUndoStack's destructor emits cleanChanged, which must not
  // reach listeners that are being destroyed themselves (the main window, on exit).
  ~MapDocument() override;

  [[nodiscard]] const SemanticMap& map() const { return map_; }
  [[nodiscard]] int level_index() const { return level_index_; }
  [[nodiscard]] const Level& level() const { return map_.levels.at(static_cast<size_t>(level_index_)); }
  [[nodiscard]] const Level& level(int index) const { return map_.levels.at(static_cast<size_t>(index)); }
  void set_level_index(int index);

  [[nodiscard]] QUndoStack* undo_stack() { return &undo_stack_; }
  // Unsaved changes: the undo stack is away from its clean state, or the content came from
  // somewhere other than the file (a recovered autosave, a new map).
  [[nodiscard]] bool is_modified() const { return !undo_stack_.isClean(); }
  void mark_saved(const std::filesystem::path& path, DiskFingerprint fingerprint);
  void mark_unsaved_content();  // no undo step returns to "clean" until the next save

  // The file this document was opened from / last saved to ("" = never saved) and what the
  // file looked like on disk then (set by mark_saved; empty until then).
  [[nodiscard]] const std::filesystem::path& path() const { return map_.path; }
  [[nodiscard]] const DiskFingerprint& disk_fingerprint() const { return fingerprint_; }
  // Writes the map to `path` with save_semantic_map (canonical, atomic), rewriting floor plan
  // image references relative to the new folder first; then the document is clean. Throws
  // floorcue::Error and leaves the document as it was when writing fails. Does not check
  // whether the file changed on disk: the caller asks the user about that first.
  void save(const std::filesystem::path& path);

  // --- Mutators (commands only) ---
  void insert_object(int level, const Object& object);
  [[nodiscard]] Object take_object(int level, int id);
  void set_object_rect(int level, int id, const Rect& rect);
  void set_object_class(int level, int id, const std::string& class_name);
  void set_room_name(int level, int id, const std::string& name);
  void set_room_category(int level, int id, const std::string& category);
  void set_room_region(int level, int id, const Polygon& region);
  void set_rooms(int level, std::vector<Room> rooms);
  void set_categories(std::vector<std::string> categories);
  void set_class_lidar_obstacle(const std::string& class_name, bool lidar_obstacle);
  void insert_sign(int level, const Sign& sign);
  [[nodiscard]] Sign take_sign(int level, int id);
  void set_sign(int level, const Sign& sign);  // replaces the sign with sign.id

  // --- Selection: document state, not part of the model and not undoable ---
  [[nodiscard]] const std::set<int>& selected_objects() const { return selected_objects_; }
  void set_selected_objects(std::set<int> ids);
  [[nodiscard]] int selected_room() const { return selected_room_; }  // -1 = none
  void set_selected_room(int id);
  // Objects or one sign are selected, never both: selecting either clears the other.
  [[nodiscard]] int selected_sign() const { return selected_sign_; }  // -1 = none
  void set_selected_sign(int id);

 Q_SIGNALS:
  void objectAdded(int level, int id);
  void objectRemoved(int level, int id);
  void objectChanged(int level, int id);
  void roomChanged(int level, int id);
  void roomsReset(int level);
  void categoriesChanged();
  void classChanged(const std::string& class_name);  // a property of the class (not its name)
  void signAdded(int level, int id);
  void signRemoved(int level, int id);
  void signChanged(int level, int id);
  void levelChanged(int level);
  void selectionChanged();
  void modifiedChanged(bool modified);
  void pathChanged();

 private:
  Level& level_mut(int index);
  Object& object_mut(int level, int id);
  Room& room_mut(int level, int id);
  Sign& sign_mut(int level, int id);
  void rebase_image_paths(const std::filesystem::path& dir);

  SemanticMap map_;
  int level_index_ = 0;
  QUndoStack undo_stack_;
  DiskFingerprint fingerprint_;
  std::set<int> selected_objects_;
  int selected_room_ = -1;
  int selected_sign_ = -1;
};

}  // namespace floorcue::editor
