#include "editor/commands/add_remove_objects.hpp"

#include <utility>

#include "editor/commands/command_text.hpp"
#include "editor/document/map_document.hpp"

namespace floorcue::editor {

namespace {

std::vector<Object> existing(const MapDocument& document, int level, const std::vector<int>& ids) {
  std::vector<Object> objects;
  for (int id : ids) {
    if (const Object* o = document.level(level).find_object(id)) objects.push_back(*o);
  }
  return objects;
}

}  // namespace

AddRemoveObjects::AddRemoveObjects(MapDocument* document, int level, std::vector<Object> objects,
                                   const QString& text)
    : QUndoCommand(text), document_(document), level_(level), objects_(std::move(objects)) {}

void AddRemoveObjects::add_objects() {
  for (const Object& o : objects_) document_->insert_object(level_, o);
}

void AddRemoveObjects::remove_objects() {
  for (const Object& o : objects_) (void)document_->take_object(level_, o.id);
}

AddObjects::AddObjects(MapDocument* document, int level, std::vector<Object> objects)
    : AddRemoveObjects(document, level, objects, QObject::tr("Add %1").arg(objects_phrase(objects))) {}

RemoveObjects::RemoveObjects(MapDocument* document, int level, const std::vector<int>& ids)
    : AddRemoveObjects(document, level, existing(*document, level, ids),
                       QObject::tr("Delete %1").arg(objects_phrase(existing(*document, level, ids)))) {}

}  // namespace floorcue::editor
