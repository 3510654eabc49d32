#pragma once

#include <vector>

#include <QUndoCommand>

#include "core/map/semantic_map.hpp"

namespace floorcue::editor {

class MapDocument;

// Replaces all rooms of a level at once (automatic segmentation re-run); undo brings the
// former rooms back with their ids, names and categories.
class ReplaceRooms final : public QUndoCommand {
 public:
  ReplaceRooms(MapDocument* document, int level, std::vector<Room> rooms, const QString& text);

  void redo() override;
  void undo() override;

 private:
  MapDocument* document_;
  int level_;
  std::vector<Room> before_;
  std::vector<Room> after_;
};

}  // namespace floorcue::editor
