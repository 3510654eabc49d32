#include "editor/commands/command_text.hpp"

#include <QObject>

namespace floorcue::editor {

QString object_phrase(const Object& object) {
  return QStringLiteral("%1 %2").arg(QString::fromStdString(object.class_name)).arg(object.id);
}

QString objects_phrase(const std::vector<Object>& objects) {
  if (objects.size() == 1) return object_phrase(objects.front());
  return QObject::tr("%1 objects").arg(objects.size());
}

QString room_phrase(const Room& room) {
  if (room.name.empty()) return QObject::tr("room %1").arg(room.id);
  return QObject::tr("room %1 \u201c%2\u201d").arg(room.id).arg(QString::fromStdString(room.name));
}

}  // namespace floorcue::editor
