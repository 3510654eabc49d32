// The Localization preview dock (issue 7): a run on a simulated log of maps/demo-office shows
// the numbers core/eval computes for the same inputs, Cancel ends a run, Compare with saved
// shows two columns, and a run over a map edited meanwhile is dropped.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QTableWidget>
#include <QUndoStack>

#include "core/eval/runner.hpp"
#include "core/map/native_format.hpp"
#include "core/sim/simulator.hpp"
#include "core/visibility/visibility_cache.hpp"
#include "editor/commands/change_object_rects.hpp"
#include "editor/document/map_document.hpp"
#include "editor/view/map_scene.hpp"
#include "editor/widgets/preview_panel.hpp"
#include "editor_test_support.hpp"

using namespace floorcue;
using namespace floorcue::editor;
using namespace floorcue::editor::test;
namespace fs = std::filesystem;

namespace {
constexpr double kLogSeconds = 12.0;
constexpr int kSimSeed = 3;
constexpr int kParticles = 300;
constexpr int kSeed = 5;
}  // namespace

class TestPreview : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<QTemporaryDir> dir_;
  std::unique_ptr<MainWindow> window_;
  ScriptedPrompts* prompts_ = nullptr;
  fs::path map_path_;

  MapDocument* doc() const { return window_->document(); }
  PreviewPanel* panel() const { return window_->preview_panel(); }
  template <typename T>
  T* child(const char* name) const {
    return panel()->findChild<T*>(name);
  }
  void set_inputs(double seconds, int particles) {
    child<QDoubleSpinBox>("previewSeconds")->setValue(seconds);
    child<QSpinBox>("previewSimSeed")->setValue(kSimSeed);
    child<QComboBox>("previewMethod")->setCurrentText("smcl");
    child<QSpinBox>("previewParticles")->setValue(particles);
    child<QSpinBox>("previewSeed")->setValue(kSeed);
  }
  bool wait_done(int timeout_ms) {
    QElapsedTimer clock;
    clock.start();
    while (panel()->runner()->running() && clock.elapsed() < timeout_ms) QTest::qWait(20);
    return !panel()->runner()->running();
  }
  QString cell(int row, int column) const {
    const QTableWidgetItem* item = child<QTableWidget>("previewResults")->item(row, column);
    return item == nullptr ? QString() : item->text();
  }
  void move_first_object() {
    const Object o = doc()->level().objects.front();
    Rect moved = o.rect;
    moved.x_min_m += 0.2;
    moved.x_max_m += 0.2;
    doc()->undo_stack()->push(
        new ChangeObjectRects(doc(), 0, {{o.id, o.rect, moved}}, ChangeObjectRects::Kind::kMove));
  }

 private Q_SLOTS:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void init() {
    dir_ = std::make_unique<QTemporaryDir>();
    for (const char* f : {"demo-office.floorcue.json", "demo-office.png", "demo-office.yaml"}) {
      fs::copy_file(fs::path(FLOORCUE_SOURCE_DIR) / "maps/demo-office" / f,
                    fs::path(dir_->path().toStdString()) / f);
    }
    map_path_ = fs::path(dir_->path().toStdString()) / "demo-office.floorcue.json";
    window_ = open_window(map_path_, prompts_);
    QVERIFY(window_ != nullptr);
    show_window(*window_);
  }

  void cleanup() { discard_window(window_, prompts_); }

  void aRunOnASimulatedLogShowsWhatCoreEvalComputes() {
    set_inputs(kLogSeconds, kParticles);
    QSignalSpy particles(panel()->runner(), &PreviewRunner::particles);
    QTest::mouseClick(child<QPushButton>("previewRun"), Qt::LeftButton);
    QVERIFY(panel()->runner()->running());
    QVERIFY(!child<QPushButton>("previewRun")->isEnabled());
    QVERIFY(wait_done(120000));
    QCOMPARE(panel()->results().size(), size_t{1});
    QVERIFY(particles.count() > 0);  // the particles were animated

    // The same inputs straight through core: simulate, then evaluate one run.
    const fs::path dir = dir_->path().toStdString();
    sim::SimulationConfig sc;
    sc.seed = kSimSeed;
    sc.duration_s = kLogSeconds;
    sim::simulate_to_file(doc()->map(), sc, dir / "log.jsonl");
    EvaluationOptions o;
    o.methods = {Method::kSmcl};
    o.runs = 1;
    o.localizer.particles = kParticles;
    o.localizer.seed = kSeed;
    o.threads = 1;
    o.runs_dir = dir / "runs";
    const EvaluationResult core = run_evaluation(doc()->map(), map_path_, {dir / "log.jsonl"}, o);
    const RunMetrics& want = core.results.front().metrics;
    const RunMetrics& got = panel()->results().front().metrics;
    QVERIFY(want.estimates > 0);
    QCOMPARE(got.estimates, want.estimates);
    QCOMPARE(got.success, want.success);
    QCOMPARE(got.convergence_s, want.convergence_s);
    QCOMPARE(got.ate_m, want.ate_m);
    QCOMPARE(panel()->results().front().estimate.size(), core.results.front().estimate.size());
    // ... and on screen.
    QCOMPARE(child<QTableWidget>("previewResults")->columnCount(), 1);
    QCOMPARE(cell(0, 0), want.success ? QString("yes") : QString("no"));
    QCOMPARE(cell(4, 0), QString::number(want.estimates));
    QCOMPARE(cell(2, 0), want.ate_m ? QString::number(*want.ate_m, 'f', 3) : QString("\u2013"));
    QVERIFY(window_->scene()->preview_particle_count() == 0);  // the paths replace the particles
  }

  void cancelEndsTheRunAndDropsItsResult() {
    // How fast the worker stops is a figure, not a test: tests/benchmarks/editor/
    // preview_cancel_benchmark prints it. Here, what cancelling does, with generous waits.
    set_inputs(400, 20000);  // minutes of work if nothing stopped it
    QSignalSpy cancelled(panel()->runner(), &PreviewRunner::cancelled);
    QSignalSpy finished(panel()->runner(), &PreviewRunner::finished);
    QTest::mouseClick(child<QPushButton>("previewRun"), Qt::LeftButton);
    QTest::qWait(300);
    QVERIFY(panel()->runner()->running());
    QVERIFY(child<QPushButton>("previewCancel")->isEnabled());
    QTest::mouseClick(child<QPushButton>("previewCancel"), Qt::LeftButton);
    QVERIFY(wait_done(60000));
    QCOMPARE(cancelled.count(), 1);
    QCOMPARE(child<QLabel>("previewStatus")->text(), QString("Cancelled."));
    QVERIFY(panel()->results().empty());
    QVERIFY(child<QPushButton>("previewRun")->isEnabled());
    QVERIFY(!child<QPushButton>("previewCancel")->isEnabled());
    // The worker really stopped: the runner has one thread, so a short run started now can
    // only finish after the cancelled one has ended. Its result is the only one delivered.
    set_inputs(kLogSeconds, kParticles);
    QTest::mouseClick(child<QPushButton>("previewRun"), Qt::LeftButton);
    QVERIFY(wait_done(120000));
    QCOMPARE(finished.count(), 1);
    QCOMPARE(cancelled.count(), 1);
    QCOMPARE(panel()->results().size(), size_t{1});
    QVERIFY(panel()->results().front().metrics.estimates > 0);
    QVERIFY(child<QLabel>("previewStatus")->text() != QString("Cancelled."));
  }

  void compareWithSavedShowsTwoResults() {
    move_first_object();  // unsaved: this map differs from the file
    set_inputs(kLogSeconds, kParticles);
    QTest::mouseClick(child<QPushButton>("previewCompare"), Qt::LeftButton);
    QVERIFY(wait_done(120000));
    QCOMPARE(panel()->results().size(), size_t{2});
    QCOMPARE(panel()->results()[0].label, QString("This map (unsaved)"));
    QCOMPARE(panel()->results()[1].label, QString("Saved file"));
    auto* table = child<QTableWidget>("previewResults");
    QCOMPARE(table->columnCount(), 2);
    QVERIFY(!cell(4, 0).isEmpty() && !cell(4, 1).isEmpty());
    // The saved file's run used (and wrote) the cache beside it, which fits the file, not the
    // edited state; the edited state's visibility went elsewhere.
    const SemanticMap saved = load_semantic_map(map_path_);
    const fs::path cache = default_visibility_cache_path(map_path_);
    QCOMPARE(check_visibility_cache(cache, saved).status, CacheCheck::Status::kMatch);
    QCOMPARE(check_visibility_cache(cache, doc()->map()).status, CacheCheck::Status::kStale);
  }

  void aRunOverAMapEditedMeanwhileIsDropped() {
    set_inputs(kLogSeconds, kParticles);
    QTest::mouseClick(child<QPushButton>("previewRun"), Qt::LeftButton);
    move_first_object();
    QVERIFY(wait_done(120000));
    QVERIFY(panel()->results().empty());
    QVERIFY(child<QLabel>("previewStatus")->text().contains("edited during the run"));
  }
};

QTEST_MAIN(TestPreview)
#include "test_preview.moc"
