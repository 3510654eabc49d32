#pragma once

#include <string>
#include <utility>

#include <QUndoCommand>

namespace floorcue::editor {

class MapDocument;

// A room's text properties (Tiled's generic ChangeValue, for rooms): the former value is
// read when the command is made and restored on undo.
class ChangeRoomProperty : public QUndoCommand {
 public:
  void redo() override { apply(after_); }
  void undo() override { apply(before_); }

 protected:
  enum class Field { kName, kCategory };
  ChangeRoomProperty(MapDocument* document, int level, int room_id, Field field, std::string value);

 private:
  void apply(const std::string& value);

  MapDocument* document_;
  int level_;
  int room_id_;
  Field field_;
  std::string before_;
  std::string after_;
};

class RenameRoom final : public ChangeRoomProperty {
 public:
  RenameRoom(MapDocument* document, int level, int room_id, std::string name)
      : ChangeRoomProperty(document, level, room_id, Field::kName, std::move(name)) {}
};

// Category "" = none.
class ChangeRoomCategory final : public ChangeRoomProperty {
 public:
  ChangeRoomCategory(MapDocument* document, int level, int room_id, std::string category)
      : ChangeRoomProperty(document, level, room_id, Field::kCategory, std::move(category)) {}
};

}  // namespace floorcue::editor
