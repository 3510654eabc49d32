#include "editor/commands/change_object_rects.hpp"

#include <utility>

#include "editor/commands/command_text.hpp"
#include "editor/document/map_document.hpp"

namespace floorcue::editor {

namespace {

QString text_for(const MapDocument& document, int level, const std::vector<ObjectRectChange>& changes,
                 ChangeObjectRects::Kind kind) {
  std::vector<Object> objects;
  for (const ObjectRectChange& c : changes) {
    if (const Object* o = document.level(level).find_object(c.id)) objects.push_back(*o);
  }
  const QString what = objects_phrase(objects);
  return kind == ChangeObjectRects::Kind::kMove ? QObject::tr("Move %1").arg(what)
                                                : QObject::tr("Resize %1").arg(what);
}

}  // namespace

ChangeObjectRects::ChangeObjectRects(MapDocument* document, int level, std::vector<ObjectRectChange> changes,
                                     Kind kind)
    : QUndoCommand(text_for(*document, level, changes, kind)),
      document_(document),
      level_(level),
      changes_(std::move(changes)) {}

void ChangeObjectRects::redo() {
  for (const ObjectRectChange& c : changes_) document_->set_object_rect(level_, c.id, c.after);
}

void ChangeObjectRects::undo() {
  for (const ObjectRectChange& c : changes_) document_->set_object_rect(level_, c.id, c.before);
}

}  // namespace floorcue::editor
