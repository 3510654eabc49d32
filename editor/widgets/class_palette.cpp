#include "editor/widgets/class_palette.hpp"

#include <QHBoxLayout>
#include <QListWidget>
#include <QPainter>
#include <QPixmap>
#include <QPushButton>
#include <QVBoxLayout>

#include "editor/document/map_document.hpp"
#include "editor/view/map_items.hpp"
#include "editor/view/map_scene.hpp"

namespace floorcue::editor {

namespace {

QIcon swatch(const QColor& color) {
  QPixmap pixmap(14, 14);
  pixmap.fill(Qt::transparent);
  QPainter painter(&pixmap);
  painter.setPen(color.darker(160));
  painter.setBrush(color);
  painter.drawRect(0, 0, 13, 13);
  return QIcon(pixmap);
}

}  // namespace

ClassPalette::ClassPalette(QWidget* parent) : QWidget(parent), list_(new QListWidget(this)) {
  list_->setObjectName("classList");
  auto* all = new QPushButton(tr("All"), this);
  auto* none = new QPushButton(tr("None"), this);
  all->setToolTip(tr("Show the objects of every class"));
  none->setToolTip(tr("Hide the objects of every class"));
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(all);
  buttons->addWidget(none);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(list_);
  layout->addLayout(buttons);
  connect(all, &QPushButton::clicked, this, [this] { set_all_visible(true); });
  connect(none, &QPushButton::clicked, this, [this] { set_all_visible(false); });
  connect(list_, &QListWidget::itemChanged, this, &ClassPalette::on_item_changed);
  connect(list_, &QListWidget::currentItemChanged, this, [this](QListWidgetItem* item) {
    if (!updating_ && item != nullptr)
      emit currentClassChanged(item->data(Qt::UserRole).toString().toStdString());
  });
}

void ClassPalette::set_document(MapDocument* document, MapScene* scene) {
  document_ = document;
  scene_ = scene;
  rebuild();
}

void ClassPalette::rebuild() {
  const std::string current = current_class();
  updating_ = true;
  list_->clear();
  if (document_ != nullptr) {
    for (const ObjectClass& c : document_->map().classes) {
      auto* item = new QListWidgetItem(list_);
      const QString name = QString::fromStdString(c.name);
      item->setText(c.dynamic ? tr("%1 (dynamic)").arg(name) : name);
      item->setData(Qt::UserRole, name);
      item->setIcon(swatch(class_color(document_->map(), c.name)));
      item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
      item->setCheckState(scene_->class_visible(c.name) ? Qt::Checked : Qt::Unchecked);
      item->setToolTip(tr("Checked: objects of this class are shown. Selected: new objects get this class."));
    }
  }
  updating_ = false;
  set_current_class(current);
  if (list_->currentItem() == nullptr && list_->count() > 0) list_->setCurrentRow(0);
}

std::string ClassPalette::current_class() const {
  const QListWidgetItem* item = list_->currentItem();
  return item == nullptr ? std::string() : item->data(Qt::UserRole).toString().toStdString();
}

void ClassPalette::set_current_class(const std::string& class_name) {
  for (int i = 0; i < list_->count(); ++i) {
    if (list_->item(i)->data(Qt::UserRole).toString().toStdString() == class_name) list_->setCurrentRow(i);
  }
}

void ClassPalette::set_all_visible(bool visible) {
  for (int i = 0; i < list_->count(); ++i)
    list_->item(i)->setCheckState(visible ? Qt::Checked : Qt::Unchecked);
}

void ClassPalette::on_item_changed(QListWidgetItem* item) {
  if (updating_ || scene_ == nullptr) return;
  scene_->set_class_visible(item->data(Qt::UserRole).toString().toStdString(),
                            item->checkState() == Qt::Checked);
}

}  // namespace floorcue::editor
