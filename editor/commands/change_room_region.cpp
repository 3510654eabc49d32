#include "editor/commands/change_room_region.hpp"

#include <utility>

#include "editor/commands/command_text.hpp"
#include "editor/document/map_document.hpp"

namespace floorcue::editor {

ChangeRoomRegion::ChangeRoomRegion(MapDocument* document, int level, int room_id, Polygon before,
                                   Polygon after)
    : document_(document),
      level_(level),
      room_id_(room_id),
      before_(std::move(before)),
      after_(std::move(after)) {
  const Room* room = document->level(level).find_room(room_id);
  setText(QObject::tr("Reshape %1").arg(room == nullptr ? QString::number(room_id) : room_phrase(*room)));
}

void ChangeRoomRegion::redo() { document_->set_room_region(level_, room_id_, after_); }
void ChangeRoomRegion::undo() { document_->set_room_region(level_, room_id_, before_); }

}  // namespace floorcue::editor
