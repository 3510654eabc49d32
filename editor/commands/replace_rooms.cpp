#include "editor/commands/replace_rooms.hpp"

#include <utility>

#include "editor/document/map_document.hpp"

namespace floorcue::editor {

ReplaceRooms::ReplaceRooms(MapDocument* document, int level, std::vector<Room> rooms, const QString& text)
    : QUndoCommand(text),
      document_(document),
      level_(level),
      before_(document->level(level).rooms),
      after_(std::move(rooms)) {}

void ReplaceRooms::redo() { document_->set_rooms(level_, after_); }
void ReplaceRooms::undo() { document_->set_rooms(level_, before_); }

}  // namespace floorcue::editor
