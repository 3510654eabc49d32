#include "editor/widgets/new_map_dialog.hpp"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace floorcue::editor {

namespace {

bool is_yaml(const QString& path) {
  return path.endsWith(".yaml", Qt::CaseInsensitive) || path.endsWith(".yml", Qt::CaseInsensitive);
}

QDoubleSpinBox* metres_spin(QWidget* parent, double min, double max, int decimals, double value) {
  auto* spin = new QDoubleSpinBox(parent);
  spin->setRange(min, max);
  spin->setDecimals(decimals);
  spin->setValue(value);
  return spin;
}

}  // namespace

NewMapDialog::NewMapDialog(QWidget* parent)
    : QDialog(parent),
      path_(new QLineEdit(this)),
      resolution_(metres_spin(this, 0.0001, 10, 4, 0.05)),
      origin_x_(metres_spin(this, -1e6, 1e6, 3, 0)),
      origin_y_(metres_spin(this, -1e6, 1e6, 3, 0)),
      hint_(new QLabel(this)) {
  setWindowTitle(tr("New map from a floor plan"));
  resolution_->setSuffix(tr(" m/px"));
  origin_x_->setSuffix(tr(" m"));
  origin_y_->setSuffix(tr(" m"));
  auto* browse_button = new QPushButton(tr("Browse\u2026"), this);
  auto* path_row = new QHBoxLayout;
  path_row->addWidget(path_, 1);
  path_row->addWidget(browse_button);
  auto* form = new QFormLayout;
  form->addRow(tr("Floor plan"), path_row);
  form->addRow(tr("Resolution"), resolution_);
  form->addRow(tr("Origin x"), origin_x_);
  form->addRow(tr("Origin y"), origin_y_);
  hint_->setWordWrap(true);
  auto* box = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(hint_);
  layout->addWidget(box);
  connect(browse_button, &QPushButton::clicked, this, &NewMapDialog::browse);
  connect(path_, &QLineEdit::textChanged, this, &NewMapDialog::update_fields);
  connect(box, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(box, &QDialogButtonBox::rejected, this, &QDialog::reject);
  update_fields();
}

void NewMapDialog::browse() {
  const QString chosen = QFileDialog::getOpenFileName(
      this, tr("Floor plan"), {},
      tr("Floor plans (*.yaml *.yml *.png *.pgm *.jpg *.tif *.bmp);;All files (*)"));
  if (!chosen.isEmpty()) path_->setText(chosen);
}

void NewMapDialog::update_fields() {
  const bool yaml = is_yaml(path_->text());
  for (QWidget* w : {static_cast<QWidget*>(resolution_), static_cast<QWidget*>(origin_x_),
                     static_cast<QWidget*>(origin_y_)}) {
    w->setEnabled(!yaml);
  }
  hint_->setText(yaml ? tr("The map_server YAML gives the image, resolution and origin.")
                      : tr("An image: give its resolution and the world position of its lower-left corner."));
}

NewMapRequest NewMapDialog::request() const {
  NewMapRequest r;
  const std::filesystem::path path = path_->text().trimmed().toStdString();
  if (is_yaml(path_->text())) {
    r.yaml = path;
  } else {
    r.image = path;
  }
  r.resolution_m_per_px = resolution_->value();
  r.origin_x_m = origin_x_->value();
  r.origin_y_m = origin_y_->value();
  return r;
}

}  // namespace floorcue::editor
