#include "editor/commands/change_room_properties.hpp"

#include <utility>

#include "core/common/error.hpp"
#include "editor/commands/command_text.hpp"
#include "editor/document/map_document.hpp"

namespace floorcue::editor {

ChangeRoomProperty::ChangeRoomProperty(MapDocument* document, int level, int room_id, Field field,
                                       std::string value)
    : document_(document), level_(level), room_id_(room_id), field_(field), after_(std::move(value)) {
  const Room* room = document->level(level).find_room(room_id);
  if (room == nullptr) throw Error("no room " + std::to_string(room_id));
  before_ = field == Field::kName ? room->name : room->category;
  const QString value_text = QString::fromStdString(after_);
  if (field == Field::kName) {
    setText(QObject::tr("Rename %1 to \u201c%2\u201d").arg(room_phrase(*room), value_text));
  } else {
    setText(QObject::tr("Set category of %1 to %2")
                .arg(room_phrase(*room), after_.empty() ? QObject::tr("none") : value_text));
  }
}

void ChangeRoomProperty::apply(const std::string& value) {
  if (field_ == Field::kName) {
    document_->set_room_name(level_, room_id_, value);
  } else {
    document_->set_room_category(level_, room_id_, value);
  }
}

}  // namespace floorcue::editor
