#include "editor/commands/change_object_class.hpp"

#include "editor/commands/command_text.hpp"
#include "editor/document/map_document.hpp"

namespace floorcue::editor {

ChangeObjectClass::ChangeObjectClass(MapDocument* document, int level, const std::vector<int>& ids,
                                     std::string class_name)
    : document_(document), level_(level), class_name_(std::move(class_name)) {
  std::vector<Object> objects;
  for (int id : ids) {
    if (const Object* o = document->level(level).find_object(id)) {
      objects.push_back(*o);
      before_.emplace_back(id, o->class_name);
    }
  }
  setText(QObject::tr("Change %1 to %2").arg(objects_phrase(objects), QString::fromStdString(class_name_)));
}

void ChangeObjectClass::redo() {
  for (const auto& [id, former] : before_) document_->set_object_class(level_, id, class_name_);
}

void ChangeObjectClass::undo() {
  for (const auto& [id, former] : before_) document_->set_object_class(level_, id, former);
}

}  // namespace floorcue::editor
