#pragma once

#include <string>

#include <QUndoCommand>

namespace floorcue::editor {

class MapDocument;

// Sets whether a class's objects are LiDAR obstacles (ObjectClass::lidar_obstacle): their
// outlines go into the beam-end model's distance transform. Refers to the class by name.
class ChangeClassLidarObstacle final : public QUndoCommand {
 public:
  ChangeClassLidarObstacle(MapDocument* document, std::string class_name, bool lidar_obstacle);

  void redo() override;
  void undo() override;

 private:
  MapDocument* document_;
  std::string class_name_;
  bool before_;
  bool after_;
};

}  // namespace floorcue::editor
