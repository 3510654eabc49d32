#pragma once

#include <vector>

#include <QUndoCommand>

#include "core/map/semantic_map.hpp"

namespace floorcue::editor {

class MapDocument;

// Adding and removing objects (Tiled's AddRemoveMapObjects): the command keeps full copies
// of the objects, so undoing a removal restores them with their ids.
class AddRemoveObjects : public QUndoCommand {
 protected:
  AddRemoveObjects(MapDocument* document, int level, std::vector<Object> objects, const QString& text);
  void add_objects();
  void remove_objects();

  MapDocument* document_;
  int level_;
  std::vector<Object> objects_;
};

// New objects (drawn, duplicated); their ids must be unused.
class AddObjects final : public AddRemoveObjects {
 public:
  AddObjects(MapDocument* document, int level, std::vector<Object> objects);
  void redo() override { add_objects(); }
  void undo() override { remove_objects(); }
};

// Deletes the objects with these ids (ids that do not exist are ignored).
class RemoveObjects final : public AddRemoveObjects {
 public:
  RemoveObjects(MapDocument* document, int level, const std::vector<int>& ids);
  void redo() override { remove_objects(); }
  void undo() override { add_objects(); }
};

}  // namespace floorcue::editor
