// Lint panel, class palette, status bar, zoom, room editing, segmentation and MAPhisto files.
#include <QCheckBox>
#include <QLabel>
#include <QTreeWidget>
#include <QUndoStack>
#include <QWheelEvent>

#include "editor/app/file_controller.hpp"
#include "editor/document/lint_runner.hpp"
#include "editor/document/map_document.hpp"
#include "editor/view/map_items.hpp"
#include "editor/view/map_scene.hpp"
#include "editor/widgets/class_palette.hpp"
#include "editor/widgets/lint_panel.hpp"
#include "editor_test_support.hpp"

using namespace floorcue;
using namespace floorcue::editor;
using namespace floorcue::editor::test;
namespace fs = std::filesystem;

class TestPanels : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<QTemporaryDir> dir_;
  std::unique_ptr<MainWindow> window_;
  ScriptedPrompts* prompts_ = nullptr;

  MapDocument* doc() const { return window_->document(); }
  MapView* view() const { return window_->view(); }
  void key(int k, Qt::KeyboardModifiers mods = {}) { QTest::keyClick(view(), static_cast<Qt::Key>(k), mods); }

  // The row of the lint list showing the finding of `rule` about object or room `id`.
  int lint_row(const std::string& rule, std::optional<int> object_id, std::optional<int> room_id) const {
    const Diagnostics& findings = window_->lint_runner()->report().findings;
    for (size_t i = 0; i < findings.size(); ++i) {
      const Diagnostic& d = findings[i];
      if (d.rule == rule && (!object_id || d.object_id == object_id) && (!room_id || d.room_id == room_id)) {
        return static_cast<int>(i);
      }
    }
    return -1;
  }

 private Q_SLOTS:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void init() {
    dir_ = std::make_unique<QTemporaryDir>();
    window_ = std::make_unique<MainWindow>();
    auto prompts = std::make_unique<ScriptedPrompts>();
    prompts_ = prompts.get();
    window_->set_prompts(std::move(prompts));
    QVERIFY(window_->open_map(copy_test_map("small-office", *dir_)));
    show_window(*window_);
    window_->findChild<QAction*>("actionSnap")->setChecked(true);
  }

  void cleanup() {
    prompts_->save_choice = UserPrompts::SaveChoice::kDiscard;
    window_.reset();
  }

  void lintPanelListsAnInjectedDefectAndClickingItSelectsTheElement() {
    QVERIFY(window_->wait_for_lint(60000));
    QCOMPARE(lint_row("FC401", 5, std::nullopt), -1);
    // Inject a defect: an object of a dynamic class (chair) is not a semantic cue (FC401).
    window_->palette()->set_current_class("chair");
    key(Qt::Key_O);
    drag(view(), {4.0, 1.0}, {4.5, 1.5});
    key(Qt::Key_Escape);
    QVERIFY(doc()->selected_objects().empty());
    QVERIFY(window_->wait_for_lint(60000));
    const int row = lint_row("FC401", 5, std::nullopt);
    QVERIFY(row >= 0);
    QCOMPARE(window_->lint_panel()->finding_count(),
             static_cast<int>(window_->lint_runner()->report().findings.size()));
    click_lint_row(*window_, row);
    QCOMPARE(doc()->selected_objects(), std::set<int>{5});

    // A room finding selects the room: room 2 has no name (FC302).
    const int room_row = lint_row("FC302", std::nullopt, 2);
    QVERIFY(room_row >= 0);
    click_lint_row(*window_, room_row);
    QCOMPARE(doc()->selected_room(), 2);
    QVERIFY(doc()->selected_objects().empty());

    // Undoing the injection removes the finding.
    key(Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(window_->wait_for_lint(60000));
    QCOMPARE(lint_row("FC401", 5, std::nullopt), -1);
  }

  void paletteHidesAndShowsClasses() {
    const QPointF table = to_scene(Point2{1.5, 2.0});
    QCOMPARE(window_->scene()->object_at(table), 2);
    window_->palette()->set_all_visible(false);
    QCOMPARE(window_->scene()->object_at(table), -1);  // hidden objects are not clicked either
    window_->palette()->set_all_visible(true);
    QCOMPARE(window_->scene()->object_at(table), 2);
    window_->scene()->set_class_visible("table", false);
    QCOMPARE(window_->scene()->object_at(table), -1);
    QCOMPARE(window_->scene()->object_at(to_scene(Point2{3.0, 2.0})), 1);  // the door stays
  }

  void paletteMakesAClassALidarObstacleUndoably() {
    auto* box = window_->palette()->findChild<QCheckBox*>("lidarObstacle");
    QVERIFY(box != nullptr);
    const auto table_item = [this]() -> ObjectItem* {
      for (QGraphicsItem* i : window_->scene()->items()) {
        if (auto* o = dynamic_cast<ObjectItem*>(i); o != nullptr && o->id() == 2) return o;
      }
      return nullptr;
    };
    window_->palette()->set_current_class("table");
    QVERIFY(!box->isChecked());
    QVERIFY(table_item() != nullptr && !table_item()->lidar_obstacle());
    const double thin_px = table_item()->pen().widthF();
    box->click();
    QVERIFY(doc()->map().find_class("table")->lidar_obstacle);
    QVERIFY(doc()->is_modified());
    QVERIFY(table_item()->lidar_obstacle());  // the view draws it as render does: thick outline
    QCOMPARE(table_item()->pen().widthF(), 3 * thin_px);
    QCOMPARE(doc()->undo_stack()->undoText(), QStringLiteral("Make table a LiDAR obstacle"));
    key(Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(!doc()->map().find_class("table")->lidar_obstacle);
    QVERIFY(!box->isChecked());
    QVERIFY(!table_item()->lidar_obstacle());
    QVERIFY(!doc()->is_modified());
    // Another class's box shows that class's flag.
    doc()->undo_stack()->redo();
    window_->palette()->set_current_class("door");
    QVERIFY(!box->isChecked());
    window_->palette()->set_current_class("table");
    QVERIFY(box->isChecked());
  }

  void statusBarShowsWorldCellAndRoomUnderTheCursor() {
    // The centre of cell (30, 19): x = (30 + 0.5) * 0.05, y = (80 - 19 - 0.5) * 0.05.
    QTest::mouseMove(view()->viewport(), px(view(), {1.525, 3.025}));
    QMouseEvent move(QEvent::MouseMove, px(view(), {1.525, 3.025}), view()->viewport()->mapToGlobal(QPoint()),
                     Qt::NoButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(view()->viewport(), &move);
    const QString text = window_->findChild<QLabel*>("cursorLabel")->text();
    QVERIFY2(text.contains("cell (30, 19)"), qPrintable(text));
    QVERIFY2(text.contains("Office A"), qPrintable(text));
    QVERIFY2(text.contains("x 1.5"), qPrintable(text));
  }

  void wheelZoomKeepsThePointUnderTheCursor() {
    const QPoint at = px(view(), {4.0, 3.0});
    const double before = view()->pixels_per_metre();
    QWheelEvent wheel(at, view()->viewport()->mapToGlobal(at), {}, {0, 240}, Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(view()->viewport(), &wheel);
    QVERIFY(view()->pixels_per_metre() > before * 1.3);
    const QPoint after = px(view(), {4.0, 3.0});
    QVERIFY2((after - at).manhattanLength() <= 2,
             qPrintable(QString("moved to %1,%2").arg(after.x()).arg(after.y())));
    key(Qt::Key_Minus);
    QVERIFY(view()->pixels_per_metre() < before * 1.3);
  }

  void roomVertexDragIsOneUndoableCommand() {
    key(Qt::Key_R);
    click(view(), {1.5, 3.0});
    QCOMPARE(doc()->selected_room(), 1);
    drag(view(), {0.1, 0.1}, {0.5, 0.6});
    const Polygon& region = doc()->level().find_room(1)->region;
    QVERIFY(std::abs(region[0].x() - 0.5) < 1e-9 && std::abs(region[0].y() - 0.6) < 1e-9);
    QCOMPARE(doc()->undo_stack()->count(), 1);
    key(Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(std::abs(doc()->level().find_room(1)->region[0].x() - 0.1) < 1e-9);
  }

  void automaticSegmentationReplacesRoomsUndoably() {
    prompts_->confirm = true;
    window_->segment_rooms();
    QCOMPARE(prompts_->confirm_questions, 1);
    // The 0.8 m door in the middle wall separates the two halves of the plan.
    QCOMPARE(doc()->level().rooms.size(), size_t{2});
    QVERIFY(doc()->level().find_room(1)->name.empty());
    QCOMPARE(doc()->undo_stack()->count(), 1);
    key(Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(doc()->level().find_room(1)->name, std::string("Office A"));
  }

  void maphistoFolderImportsAndExports() {
    const fs::path jmap = fs::path(FLOORCUE_SHARED_DATA_DIR) / "hsmcl-jmap";
    if (!fs::exists(jmap / "floor.config")) QSKIP("../shared/data/hsmcl-jmap is absent");
    QVERIFY(window_->open_map(jmap));  // a MAPhisto folder is imported on open
    QCOMPARE(doc()->level().rooms.size(), size_t{19});
    QVERIFY(doc()->path().empty());
    QVERIFY(doc()->is_modified());
    QVERIFY(!prompts_->notes.isEmpty());  // JMap's defects are reported
    const fs::path out = fs::path(dir_->path().toStdString()) / "exported";
    QVERIFY(window_->files()->export_maphisto(out));
    QVERIFY(fs::exists(out / "floor.config"));
    QVERIFY(fs::exists(out / "roomseg.png"));
    QVERIFY(!window_->files()->export_maphisto(out));  // replacing it asks; the script says no
    QCOMPARE(prompts_->confirm_questions, 1);
  }
};

QTEST_MAIN(TestPanels)
#include "test_panels.moc"
