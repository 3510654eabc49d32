#include "editor/widgets/sign_panel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QVBoxLayout>

#include "core/common/pose2.hpp"
#include "editor/commands/sign_commands.hpp"
#include "editor/document/map_document.hpp"

namespace floorcue::editor {

namespace {

// Facing as the panel shows it: degrees in (-180, 180], to its one decimal.
double facing_deg(double facing_rad) {
  return std::round(wrap_angle(facing_rad) * 1800.0 / std::numbers::pi) / 10.0;
}

}  // namespace

SignPanel::SignPanel(QWidget* parent)
    : QWidget(parent),
      text_(new QLineEdit(this)),
      room_(new QComboBox(this)),
      facing_(new QDoubleSpinBox(this)),
      details_(new QLabel(this)) {
  text_->setObjectName("signText");
  room_->setObjectName("signRoom");
  facing_->setObjectName("signFacing");
  facing_->setRange(-180.0, 180.0);
  facing_->setDecimals(1);
  facing_->setWrapping(true);
  facing_->setSuffix(QStringLiteral("\u00b0"));
  facing_->setToolTip(
      tr("Direction the sign's face points to, towards its readers (0\u00b0 = east, 90\u00b0 = north)"));
  auto* form = new QFormLayout;
  form->addRow(tr("Text"), text_);
  form->addRow(tr("Room"), room_);
  form->addRow(tr("Facing"), facing_);
  details_->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(form);
  layout->addWidget(details_);
  layout->addStretch(1);
  connect(text_, &QLineEdit::editingFinished, this, &SignPanel::commit_text);
  connect(room_, &QComboBox::activated, this, &SignPanel::commit_room);
  connect(facing_, &QDoubleSpinBox::editingFinished, this, &SignPanel::commit_facing);
  set_document(nullptr);
}

void SignPanel::set_document(MapDocument* document) {
  if (document_ != nullptr) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  if (document_ != nullptr) {
    connect(document_, &MapDocument::selectionChanged, this, &SignPanel::show_selected);
    connect(document_, &MapDocument::signChanged, this, &SignPanel::show_selected);
    connect(document_, &MapDocument::roomChanged, this, &SignPanel::rebuild_rooms);
    connect(document_, &MapDocument::roomsReset, this, &SignPanel::rebuild_rooms);
    connect(document_, &MapDocument::levelChanged, this, &SignPanel::rebuild_rooms);
  }
  rebuild_rooms();
}

void SignPanel::rebuild_rooms() {
  updating_ = true;
  room_->clear();
  room_->addItem(tr("(none)"), -1);
  if (document_ != nullptr) {
    for (const Room& room : document_->level().rooms) {
      const QString name = room.name.empty() ? tr("(unnamed)") : QString::fromStdString(room.name);
      room_->addItem(QStringLiteral("#%1  %2").arg(room.id).arg(name), room.id);
    }
  }
  updating_ = false;
  show_selected();
}

void SignPanel::show_selected() {
  const Sign* sign =
      document_ == nullptr ? nullptr : document_->level().find_sign(document_->selected_sign());
  updating_ = true;
  text_->setEnabled(sign != nullptr);
  room_->setEnabled(sign != nullptr);
  facing_->setEnabled(sign != nullptr);
  if (sign == nullptr) {
    text_->clear();
    text_->setPlaceholderText({});
    room_->setCurrentIndex(0);
    facing_->setValue(0.0);
    details_->setText(document_ == nullptr ? QString() : tr("Click a sign in the map to edit it."));
  } else {
    const Room* room = document_->level().find_room(sign->room_id);
    text_->setText(QString::fromStdString(sign->text));
    text_->setPlaceholderText(room == nullptr || room->name.empty() ? tr("(no text)")
                                                                    : QString::fromStdString(room->name));
    room_->setCurrentIndex(std::max(0, room_->findData(sign->room_id)));
    facing_->setValue(facing_deg(sign->facing_rad));
    details_->setText(tr("Sign %1 at (%2, %3) m")
                          .arg(sign->id)
                          .arg(sign->position.x(), 0, 'f', 2)
                          .arg(sign->position.y(), 0, 'f', 2));
  }
  updating_ = false;
}

void SignPanel::commit_text() {
  if (updating_ || document_ == nullptr) return;
  const Sign* sign = document_->level().find_sign(document_->selected_sign());
  const std::string text = text_->text().trimmed().toStdString();
  if (sign == nullptr || sign->text == text) return;
  document_->undo_stack()->push(new ChangeSignText(document_, document_->level_index(), sign->id, text));
}

void SignPanel::commit_room(int index) {
  if (updating_ || document_ == nullptr || index < 0) return;
  const Sign* sign = document_->level().find_sign(document_->selected_sign());
  const int room_id = room_->itemData(index).toInt();
  if (sign == nullptr || sign->room_id == room_id) return;
  document_->undo_stack()->push(new ChangeSignRoom(document_, document_->level_index(), sign->id, room_id));
}

void SignPanel::commit_facing() {
  if (updating_ || document_ == nullptr) return;
  const Sign* sign = document_->level().find_sign(document_->selected_sign());
  // Unchanged as shown: no command, and the stored facing keeps its full precision.
  if (sign == nullptr || facing_->value() == facing_deg(sign->facing_rad)) return;
  const double facing_rad = wrap_angle(facing_->value() * std::numbers::pi / 180.0);
  document_->undo_stack()->push(
      new MoveSign(document_, document_->level_index(), sign->id, sign->position, facing_rad));
}

}  // namespace floorcue::editor
