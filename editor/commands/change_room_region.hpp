#pragma once

#include <QUndoCommand>

#include "core/map/geometry.hpp"

namespace floorcue::editor {

class MapDocument;

// A room's region after its vertices were dragged: one command per drag.
class ChangeRoomRegion final : public QUndoCommand {
 public:
  ChangeRoomRegion(MapDocument* document, int level, int room_id, Polygon before, Polygon after);

  void redo() override;
  void undo() override;

 private:
  MapDocument* document_;
  int level_;
  int room_id_;
  Polygon before_;
  Polygon after_;
};

}  // namespace floorcue::editor
