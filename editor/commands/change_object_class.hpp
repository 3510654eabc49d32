#pragma once

#include <string>
#include <utility>
#include <vector>

#include <QUndoCommand>

namespace floorcue::editor {

class MapDocument;

// Gives objects another class; each object's former class is restored on undo.
class ChangeObjectClass final : public QUndoCommand {
 public:
  ChangeObjectClass(MapDocument* document, int level, const std::vector<int>& ids, std::string class_name);

  void redo() override;
  void undo() override;

 private:
  MapDocument* document_;
  int level_;
  std::string class_name_;
  std::vector<std::pair<int, std::string>> before_;  // id, former class
};

}  // namespace floorcue::editor
