#pragma once

#include <map>
#include <string>
#include <vector>

#include <QUndoCommand>

namespace floorcue::editor {

class MapDocument;

// Replaces the room category list. `renamed` maps an old category name to its new one; rooms
// in a renamed category follow it, rooms in a category that is gone get none (""), so this edit
// never leaves a room in a category the map does not list.
class ChangeCategories final : public QUndoCommand {
 public:
  ChangeCategories(MapDocument* document, std::vector<std::string> categories,
                   std::map<std::string, std::string> renamed);

  void redo() override;
  void undo() override;

 private:
  struct RoomCategory {
    int level = 0;
    int room_id = 0;
    std::string before;
    std::string after;
  };

  MapDocument* document_;
  std::vector<std::string> before_;
  std::vector<std::string> after_;
  std::vector<RoomCategory> rooms_;
};

}  // namespace floorcue::editor
