#include "editor/widgets/room_panel.hpp"

#include <cmath>

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

#include "editor/commands/change_categories.hpp"
#include "editor/commands/change_room_properties.hpp"
#include "editor/document/map_document.hpp"
#include "editor/widgets/categories_dialog.hpp"

namespace floorcue::editor {

namespace {

QString room_label(const Room& room) {
  QString text = QStringLiteral("#%1  %2").arg(room.id).arg(
      room.name.empty() ? QObject::tr("(unnamed)") : QString::fromStdString(room.name));
  if (!room.category.empty()) text += QStringLiteral("  \u2014 ") + QString::fromStdString(room.category);
  return text;
}

}  // namespace

RoomPanel::RoomPanel(QWidget* parent)
    : QWidget(parent),
      list_(new QListWidget(this)),
      name_(new QLineEdit(this)),
      category_(new QComboBox(this)),
      details_(new QLabel(this)),
      segment_button_(new QPushButton(tr("Segment rooms automatically"), this)) {
  list_->setObjectName("roomList");
  name_->setObjectName("roomName");
  category_->setObjectName("roomCategory");
  name_->setPlaceholderText(tr("e.g. the door sign"));
  auto* edit_categories_button = new QPushButton(tr("Edit\u2026"), this);
  edit_categories_button->setObjectName("editCategories");
  edit_categories_button->setToolTip(tr("Edit the list of room categories"));
  auto* category_row = new QHBoxLayout;
  category_row->addWidget(category_, 1);
  category_row->addWidget(edit_categories_button);
  auto* form = new QFormLayout;
  form->addRow(tr("Name"), name_);
  form->addRow(tr("Category"), category_row);
  details_->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(list_, 1);
  layout->addLayout(form);
  layout->addWidget(details_);
  layout->addWidget(segment_button_);
  connect(list_, &QListWidget::currentRowChanged, this, [this](int row) {
    if (updating_ || document_ == nullptr || row < 0) return;
    document_->set_selected_room(list_->item(row)->data(Qt::UserRole).toInt());
  });
  connect(name_, &QLineEdit::editingFinished, this, &RoomPanel::commit_name);
  connect(category_, &QComboBox::activated, this, &RoomPanel::commit_category);
  connect(edit_categories_button, &QPushButton::clicked, this, &RoomPanel::edit_categories);
  set_document(nullptr);
}

void RoomPanel::set_document(MapDocument* document) {
  if (document_ != nullptr) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  if (document_ != nullptr) {
    connect(document_, &MapDocument::roomChanged, this, &RoomPanel::rebuild_list);
    connect(document_, &MapDocument::roomsReset, this, &RoomPanel::rebuild_list);
    connect(document_, &MapDocument::levelChanged, this, &RoomPanel::rebuild_list);
    connect(document_, &MapDocument::categoriesChanged, this, &RoomPanel::rebuild_categories);
    connect(document_, &MapDocument::selectionChanged, this, &RoomPanel::show_selected);
  }
  rebuild_categories();
}

void RoomPanel::set_segmentation_available(bool available) {
  segmentation_available_ = available;
  show_selected();
}

void RoomPanel::rebuild_list() {
  updating_ = true;
  list_->clear();
  if (document_ != nullptr) {
    for (const Room& room : document_->level().rooms) {
      auto* item = new QListWidgetItem(room_label(room), list_);
      item->setData(Qt::UserRole, room.id);
    }
  }
  updating_ = false;
  show_selected();
}

void RoomPanel::rebuild_categories() {
  updating_ = true;
  category_->clear();
  category_->addItem(tr("(none)"), QString());
  if (document_ != nullptr) {
    for (const std::string& c : document_->map().categories) {
      category_->addItem(QString::fromStdString(c), QString::fromStdString(c));
    }
  }
  updating_ = false;
  rebuild_list();
}

void RoomPanel::show_selected() {
  const Room* room =
      document_ == nullptr ? nullptr : document_->level().find_room(document_->selected_room());
  updating_ = true;
  name_->setEnabled(room != nullptr);
  category_->setEnabled(room != nullptr);
  segment_button_->setEnabled(document_ != nullptr && segmentation_available_);
  list_->clearSelection();
  for (int i = 0; room != nullptr && i < list_->count(); ++i) {
    if (list_->item(i)->data(Qt::UserRole).toInt() == room->id) list_->setCurrentRow(i);
  }
  if (room == nullptr) {
    name_->clear();
    category_->setCurrentIndex(0);
    details_->setText(document_ == nullptr ? QString() : tr("Click a room in the map or in the list."));
  } else {
    name_->setText(QString::fromStdString(room->name));
    const int index = category_->findData(QString::fromStdString(room->category));
    if (index < 0 && !room->category.empty()) {
      // A category the map does not list (lint reports it): show it rather than hide it.
      category_->addItem(tr("%1 (not listed)").arg(QString::fromStdString(room->category)),
                         QString::fromStdString(room->category));
    }
    category_->setCurrentIndex(std::max(0, category_->findData(QString::fromStdString(room->category))));
    details_->setText(tr("Room %1: %2 m\u00b2, %3 vertices")
                          .arg(room->id)
                          .arg(std::abs(signed_area(room->region)), 0, 'f', 1)
                          .arg(room->region.size()));
  }
  updating_ = false;
}

void RoomPanel::commit_name() {
  if (updating_ || document_ == nullptr) return;
  const Room* room = document_->level().find_room(document_->selected_room());
  const std::string name = name_->text().trimmed().toStdString();
  if (room == nullptr || room->name == name) return;
  document_->undo_stack()->push(new RenameRoom(document_, document_->level_index(), room->id, name));
}

void RoomPanel::commit_category(int index) {
  if (updating_ || document_ == nullptr || index < 0) return;
  const Room* room = document_->level().find_room(document_->selected_room());
  const std::string category = category_->itemData(index).toString().toStdString();
  if (room == nullptr || room->category == category) return;
  document_->undo_stack()->push(
      new ChangeRoomCategory(document_, document_->level_index(), room->id, category));
}

void RoomPanel::edit_categories() {
  if (document_ == nullptr) return;
  CategoriesDialog dialog(document_->map().categories, this);
  if (dialog.exec() != QDialog::Accepted || dialog.categories() == document_->map().categories) return;
  document_->undo_stack()->push(new ChangeCategories(document_, dialog.categories(), dialog.renamed()));
}

}  // namespace floorcue::editor
