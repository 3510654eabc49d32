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

QString sign_phrase(const Level& level, const Sign& sign) {
  const std::string text = level.sign_text(sign);
  if (text.empty()) return QObject::tr("sign %1").arg(sign.id);
  return QObject::tr("sign %1 \u201c%2\u201d").arg(sign.id).arg(QString::fromStdString(text));
}

QString signs_phrase(const Level& level, const std::vector<Sign>& signs) {
  if (signs.size() == 1) return sign_phrase(level, signs.front());
  return QObject::tr("%1 signs").arg(signs.size());
}

}  // namespace floorcue::editor
