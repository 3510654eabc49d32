#pragma once

#include <memory>
#include <vector>

#include <QWidget>

#include "editor/document/preview_runner.hpp"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QRadioButton;
class QSpinBox;
class QTableWidget;
class QTemporaryDir;

namespace floorcue::editor {

class MapDocument;
class MapScene;

// The Localization preview dock (issue 7): a log file or a simulated random route, a method and
// a particle count; Run localizes on the map as it is now (in a worker thread, with progress and
// Cancel), animates the particles and draws the estimate against the ground truth; the success,
// ATE and convergence time of Sec. IV-B are shown as `floorcue evaluate` computes them.
// Compare with saved runs the same on the last saved file too: one column each. Results for a
// map that was edited during the run are dropped. It never edits the map.
class PreviewPanel final : public QWidget {
  Q_OBJECT

 public:
  explicit PreviewPanel(QWidget* parent = nullptr);
  ~PreviewPanel() override;

  void set_document(MapDocument* document, MapScene* scene);
  [[nodiscard]] PreviewRequest request() const;
  void run();
  void compare_with_saved();
  void cancel();
  [[nodiscard]] PreviewRunner* runner() const { return runner_; }
  [[nodiscard]] const std::vector<PreviewResult>& results() const { return results_; }

 private:
  void start(bool with_saved);
  [[nodiscard]] PreviewMap current_map() const;
  void show_results(const std::vector<PreviewResult>& results);
  void set_running(bool running);
  void browse_log();
  void browse_config();

  PreviewRunner* runner_;
  MapDocument* document_ = nullptr;
  MapScene* scene_ = nullptr;
  std::unique_ptr<QTemporaryDir> scratch_;  // visibility of unsaved states, never beside the map
  QRadioButton* use_log_;
  QRadioButton* simulate_;
  QLineEdit* log_edit_;
  QLineEdit* config_edit_;
  QDoubleSpinBox* seconds_;
  QSpinBox* sim_seed_;
  QComboBox* method_;
  QSpinBox* particles_;
  QSpinBox* seed_;
  QPushButton* run_button_;
  QPushButton* compare_button_;
  QPushButton* cancel_button_;
  QProgressBar* progress_;
  QLabel* status_;
  QTableWidget* table_;
  std::vector<PreviewResult> results_;
  uint64_t edits_ = 0;           // bumped by every edit of the document
  uint64_t edits_at_start_ = 0;  // ... and its value when the run started
};

}  // namespace floorcue::editor
