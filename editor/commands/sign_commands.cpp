#include "editor/commands/sign_commands.hpp"

#include <utility>

#include "core/common/error.hpp"
#include "editor/commands/command_text.hpp"
#include "editor/document/map_document.hpp"

namespace floorcue::editor {

namespace {

std::vector<Sign> existing_signs(const MapDocument& document, int level, const std::vector<int>& ids) {
  std::vector<Sign> signs;
  for (int id : ids) {
    if (const Sign* s = document.level(level).find_sign(id)) signs.push_back(*s);
  }
  return signs;
}

}  // namespace

AddRemoveSigns::AddRemoveSigns(MapDocument* document, int level, std::vector<Sign> signs, const QString& text)
    : QUndoCommand(text), document_(document), level_(level), signs_(std::move(signs)) {}

void AddRemoveSigns::add_signs() {
  for (const Sign& s : signs_) document_->insert_sign(level_, s);
}

void AddRemoveSigns::remove_signs() {
  for (const Sign& s : signs_) (void)document_->take_sign(level_, s.id);
}

AddSigns::AddSigns(MapDocument* document, int level, std::vector<Sign> signs, const QString& text)
    : AddRemoveSigns(
          document, level, signs,
          text.isEmpty() ? QObject::tr("Add %1").arg(signs_phrase(document->level(level), signs)) : text) {}

RemoveSigns::RemoveSigns(MapDocument* document, int level, const std::vector<int>& ids)
    : AddRemoveSigns(document, level, existing_signs(*document, level, ids),
                     QObject::tr("Delete %1")
                         .arg(signs_phrase(document->level(level), existing_signs(*document, level, ids)))) {}

ChangeSign::ChangeSign(MapDocument* document, int level, int sign_id) : document_(document), level_(level) {
  const Sign* sign = document->level(level).find_sign(sign_id);
  if (sign == nullptr) throw Error("no sign " + std::to_string(sign_id));
  before_ = *sign;
  after_ = *sign;
}

void ChangeSign::redo() { document_->set_sign(level_, after_); }

void ChangeSign::undo() { document_->set_sign(level_, before_); }

MoveSign::MoveSign(MapDocument* document, int level, int sign_id, const Point2& position, double facing_rad)
    : ChangeSign(document, level, sign_id) {
  after_.position = position;
  after_.facing_rad = facing_rad;
  const QString what = sign_phrase(document->level(level), before());
  setText(position == before().position ? QObject::tr("Turn %1").arg(what)
                                        : QObject::tr("Move %1").arg(what));
}

ChangeSignText::ChangeSignText(MapDocument* document, int level, int sign_id, std::string text)
    : ChangeSign(document, level, sign_id) {
  after_.text = std::move(text);
  const QString what = sign_phrase(document->level(level), before());
  setText(
      after_.text.empty()
          ? QObject::tr("Show the room's name on %1").arg(what)
          : QObject::tr("Set text of %1 to \u201c%2\u201d").arg(what, QString::fromStdString(after_.text)));
}

ChangeSignRoom::ChangeSignRoom(MapDocument* document, int level, int sign_id, int room_id)
    : ChangeSign(document, level, sign_id) {
  after_.room_id = room_id;
  const Level& lv = document->level(level);
  const Room* room = lv.find_room(room_id);
  setText(QObject::tr("Set room of %1 to %2")
              .arg(sign_phrase(lv, before()), room == nullptr ? QObject::tr("none") : room_phrase(*room)));
}

}  // namespace floorcue::editor
