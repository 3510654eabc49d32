#pragma once

#include <vector>

#include <QUndoCommand>

#include "core/map/geometry.hpp"

namespace floorcue::editor {

class MapDocument;

struct ObjectRectChange {
  int id = 0;
  Rect before;
  Rect after;
};

// Moves or resizes objects: one command for a whole drag (pushed on mouse release), however
// many objects it moved.
class ChangeObjectRects final : public QUndoCommand {
 public:
  enum class Kind { kMove, kResize };
  ChangeObjectRects(MapDocument* document, int level, std::vector<ObjectRectChange> changes, Kind kind);

  void redo() override;
  void undo() override;

 private:
  MapDocument* document_;
  int level_;
  std::vector<ObjectRectChange> changes_;
};

}  // namespace floorcue::editor
