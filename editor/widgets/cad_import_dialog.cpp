#include "editor/widgets/cad_import_dialog.hpp"

#include <array>
#include <exception>
#include <string>

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPixmap>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include "core/cad/cad_flags.hpp"
#include "core/cad/cad_layers.hpp"
#include "core/cad/cad_reader.hpp"
#include "editor/view/floor_plan_image.hpp"

namespace floorcue::editor {

namespace {

// Layer tree columns: name, entity count, then one check box per role.
enum Column { kName = 0, kCount = 1, kWall = 2, kDoor = 3, kLabel = 4 };
constexpr std::array<const char*, 7> kUnits{"auto", "mm", "cm", "dm", "m", "in", "ft"};
constexpr int kPreviewPx = 360;

QLineEdit* path_row(QWidget* parent, QFormLayout* form, const QString& label, const char* name,
                    QPushButton** browse) {
  auto* edit = new QLineEdit(parent);
  edit->setObjectName(name);
  *browse = new QPushButton(QStringLiteral("\u2026"), parent);
  auto* row = new QHBoxLayout;
  row->addWidget(edit, 1);
  row->addWidget(*browse);
  form->addRow(label, row);
  return edit;
}

}  // namespace

CadImportDialog::CadImportDialog(QWidget* parent)
    : QDialog(parent),
      resolution_(new QDoubleSpinBox(this)),
      units_(new QComboBox(this)),
      layers_(new QTreeWidget(this)),
      preview_(new QLabel(this)),
      message_(new QLabel(this)),
      buttons_(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this)) {
  setWindowTitle(tr("New map from CAD drawing"));
  setObjectName("cadImportDialog");
  auto* form = new QFormLayout;
  QPushButton* browse_drawing = nullptr;
  QPushButton* browse_output = nullptr;
  drawing_edit_ = path_row(this, form, tr("Drawing (.dxf, .dwg, .svg)"), "cadDrawing", &browse_drawing);
  output_edit_ = path_row(this, form, tr("New map"), "cadOutput", &browse_output);
  resolution_->setObjectName("cadResolution");
  resolution_->setDecimals(3);
  resolution_->setRange(0.005, 1.0);
  resolution_->setSingleStep(0.01);
  resolution_->setValue(CadImportOptions{}.resolution_m_per_px);
  resolution_->setSuffix(tr(" m/cell"));
  form->addRow(tr("Resolution"), resolution_);
  units_->setObjectName("cadUnits");
  for (const char* u : kUnits) units_->addItem(QString::fromLatin1(u));
  units_->setToolTip(tr("auto: the drawing's $INSUNITS; an explicit unit wins over it"));
  form->addRow(tr("Units"), units_);
  layers_->setObjectName("cadLayers");
  layers_->setColumnCount(5);
  layers_->setHeaderLabels({tr("Layer"), tr("Entities"), tr("Walls"), tr("Doors"), tr("Labels")});
  layers_->setRootIsDecorated(false);
  layers_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
  preview_->setObjectName("cadPreview");
  preview_->setMinimumSize(kPreviewPx, kPreviewPx);
  preview_->setAlignment(Qt::AlignCenter);
  message_->setObjectName("cadMessage");
  message_->setWordWrap(true);
  auto* refresh = new QPushButton(tr("Update preview"), this);
  refresh->setObjectName("cadUpdatePreview");
  auto* left = new QVBoxLayout;
  left->addLayout(form);
  left->addWidget(layers_, 1);
  left->addWidget(refresh);
  auto* body = new QHBoxLayout;
  body->addLayout(left, 1);
  body->addWidget(preview_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(body, 1);
  layout->addWidget(message_);
  layout->addWidget(buttons_);
  connect(browse_drawing, &QPushButton::clicked, this, &CadImportDialog::browse_drawing);
  connect(browse_output, &QPushButton::clicked, this, &CadImportDialog::browse_output);
  connect(drawing_edit_, &QLineEdit::editingFinished, this,
          [this] { set_drawing(drawing_edit_->text().trimmed().toStdString()); });
  connect(refresh, &QPushButton::clicked, this, &CadImportDialog::update_preview);
  connect(buttons_, &QDialogButtonBox::accepted, this, &CadImportDialog::accept);
  connect(buttons_, &QDialogButtonBox::rejected, this, &CadImportDialog::reject);
  buttons_->button(QDialogButtonBox::Ok)->setEnabled(false);
}

void CadImportDialog::show_problem(const QString& text) { message_->setText(text); }

void CadImportDialog::set_drawing(const std::filesystem::path& drawing) {
  drawing_edit_->setText(QString::fromStdString(drawing.string()));
  drawing_.reset();
  layers_->clear();
  preview_->clear();
  buttons_->button(QDialogButtonBox::Ok)->setEnabled(false);
  try {
    drawing_ = read_cad_drawing(drawing);
  } catch (const std::exception& e) {
    show_problem(QString::fromStdString(e.what()));
    return;
  }
  // The roles `floorcue cad layers` gives with the default patterns.
  const nlohmann::ordered_json listing = layers_json(*drawing_, CadLayerPatterns{});
  for (const auto& l : listing["layers"]) {
    auto* item = new QTreeWidgetItem(layers_);
    const std::string role = l["role"].get<std::string>();
    item->setText(kName, QString::fromStdString(l["name"].get<std::string>()));
    item->setText(kCount, QString::number(l["count"].get<int>()));
    item->setCheckState(kWall, role == to_string(CadLayerRole::kWall) ? Qt::Checked : Qt::Unchecked);
    item->setCheckState(kDoor, role == to_string(CadLayerRole::kDoor) ? Qt::Checked : Qt::Unchecked);
    item->setCheckState(kLabel, role == to_string(CadLayerRole::kLabel) ? Qt::Checked : Qt::Unchecked);
  }
  if (output_edit_->text().isEmpty()) {
    std::filesystem::path out = drawing;
    set_output(out.replace_extension(".floorcue.json"));
  }
  show_problem({});
  if (update_preview()) buttons_->button(QDialogButtonBox::Ok)->setEnabled(true);
}

void CadImportDialog::set_output(const std::filesystem::path& map_path) {
  output_edit_->setText(QString::fromStdString(map_path.string()));
}

CadImportOptions CadImportDialog::options() const {
  CadImportOptions o;
  o.resolution_m_per_px = resolution_->value();
  o.units = cad_units_from_string(units_->currentText().toStdString());
  // The check boxes say exactly which layers hold what: no pattern, nothing else ignored.
  o.layers.walls.clear();
  o.layers.doors.clear();
  o.layers.labels.clear();
  o.layers.ignored.clear();
  for (int i = 0; i < layers_->topLevelItemCount(); ++i) {
    const QTreeWidgetItem* item = layers_->topLevelItem(i);
    const std::string name = item->text(kName).toStdString();
    if (item->checkState(kWall) == Qt::Checked) o.layers.walls.push_back(name);
    if (item->checkState(kDoor) == Qt::Checked) o.layers.doors.push_back(name);
    if (item->checkState(kLabel) == Qt::Checked) o.layers.labels.push_back(name);
  }
  const std::filesystem::path out = output_edit_->text().trimmed().toStdString();
  o.map_path = out;
  if (!out.empty()) o.image = default_floor_plan_image(out);
  return o;
}

bool CadImportDialog::update_preview() {
  if (!drawing_) return false;
  try {
    const CadImportResult r = import_cad_drawing(*drawing_, options());
    const QImage image = floor_plan_image(r.map.levels.at(0).floor_plan.grid);
    preview_->setPixmap(QPixmap::fromImage(image).scaled(kPreviewPx, kPreviewPx, Qt::KeepAspectRatio));
    show_problem(
        tr("%1 rooms, %2 doors, units %3 (%4)")
            .arg(r.summary.rooms)
            .arg(r.summary.doors)
            .arg(QString::fromStdString(r.summary.units), QString::fromStdString(r.summary.units_source)));
    return true;
  } catch (const std::exception& e) {
    preview_->clear();
    show_problem(QString::fromStdString(e.what()));
    return false;
  }
}

void CadImportDialog::accept() {
  const std::filesystem::path out = output_edit_->text().trimmed().toStdString();
  if (!drawing_ || out.empty()) {
    show_problem(tr("Choose a drawing and where the new map goes."));
    return;
  }
  if (std::filesystem::exists(out)) {
    show_problem(tr("%1 already exists: choose another name (to update a map from its drawing, use "
                    "`floorcue cad reimport`).")
                     .arg(QString::fromStdString(out.string())));
    return;
  }
  try {
    CadImportResult r = new_map_from_cad(drawing_->path, options());
    save_map_and_floor_plans(r.map, out);
  } catch (const std::exception& e) {
    show_problem(QString::fromStdString(e.what()));
    return;
  }
  created_ = out;
  QDialog::accept();
}

void CadImportDialog::browse_drawing() {
  const QString file = QFileDialog::getOpenFileName(this, tr("CAD drawing"), QString(),
                                                    tr("CAD drawings (*.dxf *.dwg *.svg);;All files (*)"));
  if (!file.isEmpty()) set_drawing(file.toStdString());
}

void CadImportDialog::browse_output() {
  const QString file = QFileDialog::getSaveFileName(this, tr("New map"), output_edit_->text(),
                                                    tr("floorcue maps (*.floorcue.json)"));
  if (!file.isEmpty()) set_output(file.toStdString());
}

}  // namespace floorcue::editor
