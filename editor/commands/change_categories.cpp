#include "editor/commands/change_categories.hpp"

#include <algorithm>
#include <utility>

#include "editor/document/map_document.hpp"

namespace floorcue::editor {

ChangeCategories::ChangeCategories(MapDocument* document, std::vector<std::string> categories,
                                   std::map<std::string, std::string> renamed)
    : QUndoCommand(QObject::tr("Edit room categories")),
      document_(document),
      before_(document->map().categories),
      after_(std::move(categories)) {
  const auto in = [](const std::vector<std::string>& list, const std::string& c) {
    return std::find(list.begin(), list.end(), c) != list.end();
  };
  const auto& levels = document->map().levels;
  for (size_t l = 0; l < levels.size(); ++l) {
    for (const Room& room : levels[l].rooms) {
      // A category the list never held (an imported defect) is lint's business, not ours.
      if (room.category.empty() || !in(before_, room.category)) continue;
      std::string after = room.category;
      if (const auto it = renamed.find(room.category); it != renamed.end()) after = it->second;
      if (!in(after_, after)) after.clear();
      if (after != room.category) rooms_.push_back({static_cast<int>(l), room.id, room.category, after});
    }
  }
}

void ChangeCategories::redo() {
  document_->set_categories(after_);
  for (const RoomCategory& r : rooms_) document_->set_room_category(r.level, r.room_id, r.after);
}

void ChangeCategories::undo() {
  for (const RoomCategory& r : rooms_) document_->set_room_category(r.level, r.room_id, r.before);
  document_->set_categories(before_);
}

}  // namespace floorcue::editor
