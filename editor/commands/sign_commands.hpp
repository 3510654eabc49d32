#pragma once

#include <string>
#include <vector>

#include <QUndoCommand>

#include "core/map/semantic_map.hpp"

namespace floorcue::editor {

class MapDocument;

// Adding and removing signs, as AddRemoveObjects does for objects: full copies, so undoing a
// removal brings the signs back with their ids.
class AddRemoveSigns : public QUndoCommand {
 protected:
  AddRemoveSigns(MapDocument* document, int level, std::vector<Sign> signs, const QString& text);
  void add_signs();
  void remove_signs();

  MapDocument* document_;
  int level_;
  std::vector<Sign> signs_;
};

// New signs (placed by hand or by "Place door signs", all in one step); their ids must be unused.
class AddSigns final : public AddRemoveSigns {
 public:
  AddSigns(MapDocument* document, int level, std::vector<Sign> signs, const QString& text = {});
  void redo() override { add_signs(); }
  void undo() override { remove_signs(); }
};

// Deletes the signs with these ids (ids that do not exist are ignored).
class RemoveSigns final : public AddRemoveSigns {
 public:
  RemoveSigns(MapDocument* document, int level, const std::vector<int>& ids);
  void redo() override { remove_signs(); }
  void undo() override { add_signs(); }
};

// One sign's fields before and after an edit (Tiled's ChangeValue, for signs); the subclasses
// say which edit it was. The sign is found by its id when the command is made.
class ChangeSign : public QUndoCommand {
 public:
  void redo() override;
  void undo() override;

 protected:
  ChangeSign(MapDocument* document, int level, int sign_id);
  [[nodiscard]] const Sign& before() const { return before_; }
  Sign after_;

 private:
  MapDocument* document_;
  int level_;
  Sign before_;
};

// Where a sign hangs and which way it faces: a drag (one command, pushed on release, as
// moving objects is) or an edit of its facing.
class MoveSign final : public ChangeSign {
 public:
  MoveSign(MapDocument* document, int level, int sign_id, const Point2& position, double facing_rad);
};

// Text "" = the room's name.
class ChangeSignText final : public ChangeSign {
 public:
  ChangeSignText(MapDocument* document, int level, int sign_id, std::string text);
};

// Room -1 = none.
class ChangeSignRoom final : public ChangeSign {
 public:
  ChangeSignRoom(MapDocument* document, int level, int sign_id, int room_id);
};

}  // namespace floorcue::editor
