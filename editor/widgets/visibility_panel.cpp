#include "editor/widgets/visibility_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTreeWidget>
#include <QUndoStack>
#include <QVBoxLayout>

#include "editor/document/map_document.hpp"
#include "editor/document/visibility_runner.hpp"
#include "editor/view/map_scene.hpp"
#include "editor/view/visibility_overlay.hpp"

namespace floorcue::editor {

VisibilityPanel::VisibilityPanel(VisibilityRunner* runner, QWidget* parent)
    : QWidget(parent),
      runner_(runner),
      class_combo_(new QComboBox(this)),
      overlay_check_(new QCheckBox(tr("Show on the map"), this)),
      status_(new QLabel(this)),
      see_button_(new QPushButton(tr("See from here (V)"), this)),
      here_label_(new QLabel(this)),
      objects_(new QTreeWidget(this)) {
  class_combo_->setObjectName("visibilityClass");
  overlay_check_->setObjectName("visibilityOverlay");
  overlay_check_->setToolTip(tr("Colour each free cell by how many bearing bins see the class"));
  status_->setObjectName("visibilityStatus");
  status_->setWordWrap(true);
  see_button_->setObjectName("seeFromHere");
  see_button_->setCheckable(true);
  see_button_->setToolTip(tr("Click on the map: the bearings in which each class is visible from there"));
  here_label_->setObjectName("seeFromHereLabel");
  here_label_->setWordWrap(true);
  objects_->setObjectName("visibleObjects");
  objects_->setColumnCount(3);
  objects_->setHeaderLabels({tr("Object"), tr("Class"), tr("Bins")});
  objects_->setRootIsDecorated(false);
  objects_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(class_combo_);
  layout->addWidget(overlay_check_);
  layout->addWidget(status_);
  layout->addWidget(see_button_);
  layout->addWidget(here_label_);
  layout->addWidget(objects_, 1);
  connect(class_combo_, &QComboBox::currentIndexChanged, this, &VisibilityPanel::refresh_overlay);
  connect(overlay_check_, &QCheckBox::toggled, this, &VisibilityPanel::refresh_overlay);
  connect(runner_, &VisibilityRunner::started, this, [this] { status_->setText(runner_->status_text()); });
  connect(runner_, &VisibilityRunner::mapReady, this, &VisibilityPanel::refresh_overlay);
}

void VisibilityPanel::set_document(MapDocument* document, MapScene* scene) {
  if (document_ != nullptr) disconnect(document_, nullptr, this, nullptr);
  if (document_ != nullptr) disconnect(document_->undo_stack(), nullptr, this, nullptr);
  document_ = document;
  scene_ = scene;
  from_.reset();
  visible_.clear();
  objects_->clear();
  here_label_->clear();
  fill_classes();
  if (document_ != nullptr) {
    // The objects seen from the picked point follow every edit (cheap: one cell's rays).
    connect(document_->undo_stack(), &QUndoStack::indexChanged, this, &VisibilityPanel::refresh_from_here);
    connect(document_, &MapDocument::levelChanged, this, [this] {
      from_.reset();
      refresh_from_here();
    });
  }
  refresh_overlay();
}

void VisibilityPanel::fill_classes() {
  const QString previous = class_combo_->currentText();
  const QSignalBlocker block(class_combo_);
  class_combo_->clear();
  if (document_ == nullptr) return;
  for (const ObjectClass& c : document_->map().classes) {
    if (!c.dynamic) class_combo_->addItem(QString::fromStdString(c.name));  // dynamic: not modelled
  }
  const int keep = class_combo_->findText(previous);
  class_combo_->setCurrentIndex(keep >= 0 ? keep : 0);
}

std::string VisibilityPanel::current_class() const { return class_combo_->currentText().toStdString(); }

void VisibilityPanel::set_current_class(const std::string& name) {
  class_combo_->setCurrentIndex(class_combo_->findText(QString::fromStdString(name)));
}

void VisibilityPanel::set_overlay_shown(bool shown) { overlay_check_->setChecked(shown); }

void VisibilityPanel::refresh_overlay() {
  status_->setText(runner_->status_text());
  if (scene_ == nullptr) return;
  const auto vis = runner_->map();
  const int class_index = document_->map().class_index(current_class());
  if (!overlay_check_->isChecked() || vis == nullptr || !vis->modelled(class_index)) {
    scene_->set_visibility_overlay({});
    return;
  }
  scene_->set_visibility_overlay(visibility_heat_image(*vis, class_index));
}

void VisibilityPanel::show_from(const Point2& world) {
  from_ = world;
  refresh_from_here();
}

void VisibilityPanel::refresh_from_here() {
  visible_.clear();
  objects_->clear();
  if (scene_ == nullptr || !from_) {
    if (scene_ != nullptr) scene_->set_rays({});
    here_label_->clear();
    return;
  }
  const OccupancyGrid& grid = document_->level().floor_plan.grid;
  const Eigen::Vector2i cell = grid.empty() ? Eigen::Vector2i(-1, -1) : grid.world_to_cell(*from_);
  const auto level = static_cast<size_t>(document_->level_index());
  if (!grid.empty() && grid.contains(cell.x(), cell.y())) {
    visible_ = objects_visible_from(document_->map(), level, runner_->config(), cell.x(), cell.y());
  }
  scene_->set_rays(visible_rays(document_->map(), grid, runner_->config(), *from_, visible_));
  const QString at = tr("x %1 m, y %2 m").arg(from_->x(), 0, 'f', 2).arg(from_->y(), 0, 'f', 2);
  here_label_->setText(
      visible_.empty() ? tr("Nothing visible from %1 (not a free cell, or no object in sight)").arg(at)
                       : tr("%n object(s) visible from %1", "", static_cast<int>(visible_.size())).arg(at));
  for (const VisibleObject& o : visible_) {
    auto* item = new QTreeWidgetItem(objects_);
    item->setText(0, QString::number(o.object_id));
    item->setText(1, QString::fromStdString(o.class_name));
    item->setText(2, QString::number(o.bins.count()));
  }
}

}  // namespace floorcue::editor
