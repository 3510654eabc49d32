#include "editor/widgets/class_palette.hpp"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QListWidget>
#include <QPainter>
#include <QPixmap>
#include <QPushButton>
#include <QVBoxLayout>

#include "editor/commands/change_class_lidar_obstacle.hpp"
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

// The list's label of a class: its name and what sets it apart.
QString class_label(const ObjectClass& c) {
  QString label = QString::fromStdString(c.name);
  if (c.dynamic) label = QObject::tr("%1 (dynamic)").arg(label);
  if (c.lidar_obstacle) label = QObject::tr("%1 [LiDAR]").arg(label);
  return label;
}

}  // namespace

ClassPalette::ClassPalette(QWidget* parent)
    : QWidget(parent), list_(new QListWidget(this)), obstacle_(new QCheckBox(tr("LiDAR obstacle"), this)) {
  list_->setObjectName("classList");
  obstacle_->setObjectName("lidarObstacle");
  obstacle_->setToolTip(
      tr("The LiDAR sees objects of the selected class (cabinets, counters): their outlines join the "
         "walls in the localizer's beam-end model. Drawn with a thick outline."));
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
  layout->addWidget(obstacle_);
  layout->addLayout(buttons);
  connect(obstacle_, &QCheckBox::toggled, this, &ClassPalette::on_obstacle_toggled);
  connect(all, &QPushButton::clicked, this, [this] { set_all_visible(true); });
  connect(none, &QPushButton::clicked, this, [this] { set_all_visible(false); });
  connect(list_, &QListWidget::itemChanged, this, &ClassPalette::on_item_changed);
  connect(list_, &QListWidget::currentItemChanged, this, [this](QListWidgetItem* item) {
    update_obstacle_box();
    if (!updating_ && item != nullptr)
      emit currentClassChanged(item->data(Qt::UserRole).toString().toStdString());
  });
}

void ClassPalette::set_document(MapDocument* document, MapScene* scene) {
  if (document_ != nullptr) disconnect(document_, nullptr, this, nullptr);
  document_ = document;
  scene_ = scene;
  if (document_ != nullptr) {
    connect(document_, &MapDocument::classChanged, this, [this](const std::string& class_name) {
      const ObjectClass* c = document_->map().find_class(class_name);
      for (int i = 0; c != nullptr && i < list_->count(); ++i) {
        QListWidgetItem* item = list_->item(i);
        if (item->data(Qt::UserRole).toString().toStdString() != class_name) continue;
        const bool was = updating_;
        updating_ = true;
        item->setText(class_label(*c));
        updating_ = was;
      }
      update_obstacle_box();
    });
  }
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
      item->setText(class_label(c));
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

void ClassPalette::update_obstacle_box() {
  const ObjectClass* c = document_ == nullptr ? nullptr : document_->map().find_class(current_class());
  const QSignalBlocker block(obstacle_);
  obstacle_->setEnabled(c != nullptr);
  obstacle_->setChecked(c != nullptr && c->lidar_obstacle);
}

void ClassPalette::on_obstacle_toggled(bool checked) {
  const ObjectClass* c = document_ == nullptr ? nullptr : document_->map().find_class(current_class());
  if (c == nullptr || c->lidar_obstacle == checked) return;
  document_->undo_stack()->push(new ChangeClassLidarObstacle(document_, c->name, checked));
}

void ClassPalette::on_item_changed(QListWidgetItem* item) {
  if (updating_ || scene_ == nullptr) return;
  scene_->set_class_visible(item->data(Qt::UserRole).toString().toStdString(),
                            item->checkState() == Qt::Checked);
}

}  // namespace floorcue::editor
