#include "editor/commands/change_class_lidar_obstacle.hpp"

#include <utility>

#include "editor/document/map_document.hpp"

namespace floorcue::editor {

ChangeClassLidarObstacle::ChangeClassLidarObstacle(MapDocument* document, std::string class_name,
                                                   bool lidar_obstacle)
    : document_(document), class_name_(std::move(class_name)), after_(lidar_obstacle) {
  const ObjectClass* c = document->map().find_class(class_name_);
  before_ = c != nullptr && c->lidar_obstacle;
  const QString name = QString::fromStdString(class_name_);
  setText(after_ ? QObject::tr("Make %1 a LiDAR obstacle").arg(name)
                 : QObject::tr("Make %1 no LiDAR obstacle").arg(name));
}

void ChangeClassLidarObstacle::redo() { document_->set_class_lidar_obstacle(class_name_, after_); }

void ChangeClassLidarObstacle::undo() { document_->set_class_lidar_obstacle(class_name_, before_); }

}  // namespace floorcue::editor
