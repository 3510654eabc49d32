#include "editor/widgets/preview_panel.hpp"

#include <numbers>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QVBoxLayout>

#include "core/map/native_format.hpp"
#include "editor/document/map_document.hpp"
#include "editor/view/map_scene.hpp"

namespace floorcue::editor {

namespace {

const char* const kMethods[] = {"mcl", "hmcl", "smcl", "hsmcl", "tmcl", "amcl"};

QString optional_number(const std::optional<double>& v, double scale, int decimals) {
  return v ? QString::number(*v * scale, 'f', decimals) : QStringLiteral("\u2013");
}

QPolygonF path_of(const std::vector<StampedPose>& poses) {
  QPolygonF p;
  for (const StampedPose& s : poses) p << QPointF(s.pose.x_m, s.pose.y_m);
  return p;
}

QPolygonF path_of(const std::vector<GroundTruthRecord>& truth) {
  QPolygonF p;
  for (const GroundTruthRecord& g : truth) p << QPointF(g.pose.x_m, g.pose.y_m);
  return p;
}

}  // namespace

PreviewPanel::PreviewPanel(QWidget* parent)
    : QWidget(parent),
      runner_(new PreviewRunner(this)),
      scratch_(std::make_unique<QTemporaryDir>()),
      use_log_(new QRadioButton(tr("Log file"), this)),
      simulate_(new QRadioButton(tr("Simulate a random route"), this)),
      log_edit_(new QLineEdit(this)),
      config_edit_(new QLineEdit(this)),
      seconds_(new QDoubleSpinBox(this)),
      sim_seed_(new QSpinBox(this)),
      method_(new QComboBox(this)),
      particles_(new QSpinBox(this)),
      seed_(new QSpinBox(this)),
      run_button_(new QPushButton(tr("Run"), this)),
      compare_button_(new QPushButton(tr("Compare with saved"), this)),
      cancel_button_(new QPushButton(tr("Cancel"), this)),
      progress_(new QProgressBar(this)),
      status_(new QLabel(this)),
      table_(new QTableWidget(5, 0, this)) {
  use_log_->setObjectName("previewUseLog");
  simulate_->setObjectName("previewSimulate");
  simulate_->setChecked(true);
  log_edit_->setObjectName("previewLog");
  log_edit_->setPlaceholderText(tr("log.jsonl(.gz)"));
  config_edit_->setObjectName("previewConfig");
  config_edit_->setPlaceholderText(tr("defaults (or a localizer.json, e.g. from floorcue calibrate)"));
  seconds_->setObjectName("previewSeconds");
  seconds_->setRange(2, 3600);
  seconds_->setValue(30);
  seconds_->setSuffix(tr(" s"));
  sim_seed_->setObjectName("previewSimSeed");
  sim_seed_->setRange(0, 1000000);
  sim_seed_->setValue(1);
  method_->setObjectName("previewMethod");
  for (const char* m : kMethods) method_->addItem(QString::fromLatin1(m));
  method_->setCurrentText("smcl");
  particles_->setObjectName("previewParticles");
  particles_->setRange(10, 1000000);
  particles_->setSingleStep(500);
  particles_->setValue(2000);
  seed_->setObjectName("previewSeed");
  seed_->setRange(0, 1000000);
  seed_->setValue(1);
  run_button_->setObjectName("previewRun");
  compare_button_->setObjectName("previewCompare");
  cancel_button_->setObjectName("previewCancel");
  progress_->setObjectName("previewProgress");
  status_->setObjectName("previewStatus");
  status_->setWordWrap(true);
  table_->setObjectName("previewResults");
  table_->setVerticalHeaderLabels(
      {tr("Success"), tr("Convergence (s)"), tr("ATE (m)"), tr("ATE (\u00b0)"), tr("Estimates")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);

  auto* browse = new QPushButton(tr("\u2026"), this);
  browse->setObjectName("previewBrowse");
  auto* log_row = new QHBoxLayout;
  log_row->addWidget(log_edit_, 1);
  log_row->addWidget(browse);
  auto* sim_row = new QHBoxLayout;
  sim_row->addWidget(seconds_);
  sim_row->addWidget(new QLabel(tr("seed"), this));
  sim_row->addWidget(sim_seed_);
  auto* form = new QFormLayout;
  form->addRow(use_log_, log_row);
  form->addRow(simulate_, sim_row);
  form->addRow(tr("Method"), method_);
  form->addRow(tr("Particles"), particles_);
  form->addRow(tr("Seed"), seed_);
  auto* browse_config = new QPushButton(tr("\u2026"), this);
  browse_config->setObjectName("previewBrowseConfig");
  auto* config_row = new QHBoxLayout;
  config_row->addWidget(config_edit_, 1);
  config_row->addWidget(browse_config);
  form->addRow(tr("Config"), config_row);
  connect(browse_config, &QPushButton::clicked, this, &PreviewPanel::browse_config);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(run_button_);
  buttons->addWidget(compare_button_);
  buttons->addWidget(cancel_button_);
  // Inputs on the left, the numbers beside them: the dock is wide and low.
  auto* inputs = new QVBoxLayout;
  inputs->addLayout(form);
  inputs->addLayout(buttons);
  inputs->addWidget(progress_);
  inputs->addWidget(status_);
  inputs->addStretch(1);
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(inputs, 1);
  layout->addWidget(table_, 1);

  connect(browse, &QPushButton::clicked, this, &PreviewPanel::browse_log);
  connect(run_button_, &QPushButton::clicked, this, &PreviewPanel::run);
  connect(compare_button_, &QPushButton::clicked, this, &PreviewPanel::compare_with_saved);
  connect(cancel_button_, &QPushButton::clicked, this, &PreviewPanel::cancel);
  connect(runner_, &PreviewRunner::progress, this, [this](int percent, const QString& stage) {
    if (!runner_->running()) return;
    progress_->setValue(percent);
    status_->setText(stage);
  });
  connect(runner_, &PreviewRunner::particles, this, [this](const QVector<QPointF>& points, double) {
    if (runner_->running() && scene_ != nullptr) scene_->set_preview(points, {}, {});
  });
  connect(runner_, &PreviewRunner::finished, this, &PreviewPanel::show_results);
  connect(runner_, &PreviewRunner::failed, this, [this](const QString& why) {
    set_running(false);
    status_->setText(tr("Failed: %1").arg(why));
  });
  connect(runner_, &PreviewRunner::cancelled, this, [this] {
    set_running(false);
    status_->setText(tr("Cancelled."));
  });
  set_running(false);
}

PreviewPanel::~PreviewPanel() = default;

void PreviewPanel::set_document(MapDocument* document, MapScene* scene) {
  if (runner_->running()) runner_->cancel();
  if (document_ != nullptr) disconnect(document_->undo_stack(), nullptr, this, nullptr);
  document_ = document;
  scene_ = scene;
  results_.clear();
  table_->setColumnCount(0);
  status_->clear();
  if (document_ != nullptr)
    connect(document_->undo_stack(), &QUndoStack::indexChanged, this, [this] { ++edits_; });
  set_running(false);
}

PreviewRequest PreviewPanel::request() const {
  PreviewRequest r;
  if (use_log_->isChecked()) r.log = log_edit_->text().trimmed().toStdString();
  r.simulate_s = seconds_->value();
  r.simulate_seed = static_cast<uint64_t>(sim_seed_->value());
  r.method = method_from_string(method_->currentText().toStdString());
  r.particles = static_cast<size_t>(particles_->value());
  r.seed = static_cast<uint64_t>(seed_->value());
  r.config = config_edit_->text().trimmed().toStdString();
  return r;
}

PreviewMap PreviewPanel::current_map() const {
  PreviewMap m;
  m.label = document_->is_modified() || document_->path().empty() ? tr("This map (unsaved)") : tr("This map");
  m.map = std::make_shared<const SemanticMap>(document_->map());
  m.path = document_->path();
  m.level = static_cast<size_t>(document_->level_index());
  // The cache beside the file is for the file: an unsaved state gets one of its own.
  if (document_->is_modified() || m.path.empty())
    m.visibility_file = std::filesystem::path(scratch_->path().toStdString()) / "unsaved.visibility";
  return m;
}

void PreviewPanel::run() { start(false); }
void PreviewPanel::compare_with_saved() { start(true); }
void PreviewPanel::cancel() { runner_->cancel(); }

void PreviewPanel::start(bool with_saved) {
  if (document_ == nullptr) return;
  if (use_log_->isChecked() && log_edit_->text().trimmed().isEmpty()) {
    status_->setText(tr("Choose a log file first, or simulate a route."));
    return;
  }
  std::vector<PreviewMap> maps{current_map()};
  if (with_saved) {
    if (document_->path().empty()) {
      status_->setText(tr("The map was never saved: there is no saved version to compare with."));
      return;
    }
    PreviewMap saved;
    saved.label = tr("Saved file");
    saved.path = document_->path();
    saved.level = maps.front().level;
    try {
      saved.map = std::make_shared<const SemanticMap>(load_semantic_map(saved.path));
    } catch (const std::exception& e) {
      status_->setText(tr("Cannot read the saved file: %1").arg(QString::fromStdString(e.what())));
      return;
    }
    maps.push_back(std::move(saved));
  }
  edits_at_start_ = edits_;
  results_.clear();
  if (scene_ != nullptr) scene_->set_preview({}, {}, {});
  progress_->setValue(0);
  set_running(true);
  runner_->start(std::move(maps), request());
}

void PreviewPanel::set_running(bool running) {
  const bool ready = !running && document_ != nullptr;
  run_button_->setEnabled(ready);
  compare_button_->setEnabled(ready && !document_->path().empty());
  cancel_button_->setEnabled(running);
}

void PreviewPanel::show_results(const std::vector<PreviewResult>& results) {
  set_running(false);
  progress_->setValue(100);
  if (edits_ != edits_at_start_) {
    status_->setText(tr("The map was edited during the run: its results are dropped. Run again."));
    return;
  }
  results_ = results;
  table_->setColumnCount(static_cast<int>(results.size()));
  QStringList labels;
  for (size_t c = 0; c < results.size(); ++c) {
    const RunMetrics& m = results[c].metrics;
    labels << results[c].label;
    const QStringList cells{m.success ? tr("yes") : tr("no"), optional_number(m.convergence_s, 1.0, 1),
                            optional_number(m.ate_m, 1.0, 3),
                            optional_number(m.ate_rad, 180.0 / std::numbers::pi, 1),
                            QString::number(m.estimates)};
    for (int row = 0; row < cells.size(); ++row)
      table_->setItem(row, static_cast<int>(c), new QTableWidgetItem(cells[row]));
  }
  table_->setHorizontalHeaderLabels(labels);
  status_->setText(tr("Done: red is the estimate, green the ground truth."));
  if (scene_ != nullptr && !results.empty())
    scene_->set_preview({}, path_of(results.front().estimate), path_of(results.front().truth));
}

void PreviewPanel::browse_log() {
  const QString file = QFileDialog::getOpenFileName(this, tr("Log to localize"), QString(),
                                                    tr("Logs (*.jsonl *.jsonl.gz);;All files (*)"));
  if (file.isEmpty()) return;
  log_edit_->setText(file);
  use_log_->setChecked(true);
}

void PreviewPanel::browse_config() {
  const QString file = QFileDialog::getOpenFileName(this, tr("Localizer configuration"), QString(),
                                                    tr("Localizer config (*.json);;All files (*)"));
  if (!file.isEmpty()) config_edit_->setText(file);
}

}  // namespace floorcue::editor
