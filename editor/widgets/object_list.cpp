#include "editor/widgets/object_list.hpp"

#include <set>

#include <QComboBox>
#include <QLineEdit>
#include <QListWidget>
#include <QVBoxLayout>

#include "editor/document/map_document.hpp"
#include "editor/view/map_items.hpp"

namespace floorcue::editor {

ObjectList::ObjectList(QWidget* parent)
    : QWidget(parent),
      room_(new QComboBox(this)),
      filter_(new QLineEdit(this)),
      list_(new QListWidget(this)) {
  room_->setObjectName("objectRoom");
  filter_->setObjectName("objectFilter");
  list_->setObjectName("objectList");
  filter_->setPlaceholderText(tr("Filter by class or id"));
  filter_->setClearButtonEnabled(true);
  list_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(room_);
  layout->addWidget(filter_);
  layout->addWidget(list_, 1);
  connect(room_, &QComboBox::currentIndexChanged, this, &ObjectList::rebuild);
  connect(filter_, &QLineEdit::textChanged, this, &ObjectList::rebuild);
  connect(list_, &QListWidget::itemSelectionChanged, this, &ObjectList::push_selection);
  connect(list_, &QListWidget::itemDoubleClicked, this, [this](QListWidgetItem* item) {
    if (const Object* o = document_->level().find_object(item->data(Qt::UserRole).toInt())) {
      emit frameRequested(o->rect.normalized());
    }
  });
}

void ObjectList::set_document(MapDocument* document) {
  if (document_ != nullptr) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  if (document_ != nullptr) {
    for (auto signal : {&MapDocument::objectAdded, &MapDocument::objectRemoved, &MapDocument::objectChanged,
                        &MapDocument::roomChanged}) {
      connect(document_, signal, this, &ObjectList::rebuild);
    }
    connect(document_, &MapDocument::roomsReset, this, &ObjectList::rebuild_rooms);
    connect(document_, &MapDocument::levelChanged, this, &ObjectList::rebuild_rooms);
    connect(document_, &MapDocument::selectionChanged, this, &ObjectList::show_selection);
    connect(document_, &MapDocument::selectionChanged, this, [this] {
      // Follow the room picked in the map, so its objects are at hand.
      const int index = room_->findData(document_->selected_room());
      if (document_->selected_room() >= 0 && index >= 0) room_->setCurrentIndex(index);
    });
  }
  rebuild_rooms();
}

void ObjectList::set_filter_text(const QString& text) { filter_->setText(text); }

int ObjectList::row_count() const { return list_->count(); }

void ObjectList::rebuild_rooms() {
  const QVariant current = room_->currentData();
  updating_ = true;
  room_->clear();
  room_->addItem(tr("All rooms"), kAllRooms);
  room_->addItem(tr("In no room"), kNoRoom);
  if (document_ != nullptr) {
    for (const Room& r : document_->level().rooms) {
      room_->addItem(r.name.empty() ? tr("Room %1").arg(r.id) : QString::fromStdString(r.name), r.id);
    }
  }
  room_->setCurrentIndex(std::max(0, room_->findData(current)));
  updating_ = false;
  rebuild();
}

bool ObjectList::matches(const Object& object) const {
  const int room = room_->currentData().toInt();
  if (room != kAllRooms) {
    const std::vector<int> in = document_->level().rooms_at(object.rect.normalized().center());
    const bool member = room == kNoRoom ? in.empty() : std::find(in.begin(), in.end(), room) != in.end();
    if (!member) return false;
  }
  const QString filter = filter_->text().trimmed();
  return filter.isEmpty() ||
         QString::fromStdString(object.class_name).contains(filter, Qt::CaseInsensitive) ||
         QString::number(object.id) == filter;
}

void ObjectList::rebuild() {
  if (updating_) return;
  updating_ = true;
  list_->clear();
  if (document_ != nullptr) {
    for (const Object& o : document_->level().objects) {
      if (!matches(o)) continue;
      const Rect r = o.rect.normalized();
      auto* item = new QListWidgetItem(QStringLiteral("#%1  %2  %3 \u00d7 %4 m")
                                           .arg(o.id)
                                           .arg(QString::fromStdString(o.class_name))
                                           .arg(r.width_m(), 0, 'f', 2)
                                           .arg(r.height_m(), 0, 'f', 2),
                                       list_);
      item->setData(Qt::UserRole, o.id);
      item->setForeground(class_color(document_->map(), o.class_name).darker(130));
    }
  }
  updating_ = false;
  show_selection();
}

void ObjectList::show_selection() {
  if (document_ == nullptr) return;
  updating_ = true;
  for (int i = 0; i < list_->count(); ++i) {
    QListWidgetItem* item = list_->item(i);
    item->setSelected(document_->selected_objects().contains(item->data(Qt::UserRole).toInt()));
  }
  updating_ = false;
}

void ObjectList::push_selection() {
  if (updating_ || document_ == nullptr) return;
  std::set<int> ids;
  for (const QListWidgetItem* item : list_->selectedItems()) ids.insert(item->data(Qt::UserRole).toInt());
  document_->set_selected_objects(ids);
}

}  // namespace floorcue::editor
