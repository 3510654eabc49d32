// The Visibility dock (issue 7): heat-map overlay, incremental updates after edits, see from
// here, and reuse of the cache file beside the map.
#include <QComboBox>
#include <QPushButton>
#include <QTreeWidget>
#include <QUndoStack>

#include "core/visibility/visibility_cache.hpp"
#include "editor/commands/change_object_rects.hpp"
#include "editor/document/map_document.hpp"
#include "editor/document/visibility_runner.hpp"
#include "editor/view/map_scene.hpp"
#include "editor/widgets/class_palette.hpp"
#include "editor/widgets/visibility_panel.hpp"
#include "editor_test_support.hpp"

using namespace floorcue;
using namespace floorcue::editor;
using namespace floorcue::editor::test;
namespace fs = std::filesystem;

namespace {
// small-office: two rooms split by a wall at x = 3 m with a door gap at y 1.6..2.4 m; the
// table (id 2) is in the left room, the sink (id 3) in the right one.
const Point2 kLeftRoom{0.5, 3.0};  // the door gap is out of its line to the sink
constexpr int kTable = 2;
constexpr int kSink = 3;
}  // namespace

class TestVisibility : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<QTemporaryDir> dir_;
  std::unique_ptr<MainWindow> window_;
  ScriptedPrompts* prompts_ = nullptr;
  fs::path map_path_;

  MapDocument* doc() const { return window_->document(); }
  VisibilityRunner* runner() const { return window_->visibility_runner(); }
  VisibilityPanel* panel() const { return window_->visibility_panel(); }

  // The runner's map equals a full build of the document's current state.
  void verify_equals_full_build() {
    QVERIFY(window_->wait_for_visibility(60000));
    QVERIFY(runner()->up_to_date());
    QVERIFY(runner()->map() != nullptr);
    const VisibilityMap full = VisibilityMap::build(doc()->map(), 0, runner()->config());
    QVERIFY(*runner()->map() == full);
  }

 private Q_SLOTS:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void init() {
    dir_ = std::make_unique<QTemporaryDir>();
    map_path_ = copy_test_map("small-office", *dir_);
    window_ = open_window(map_path_, prompts_);
    QVERIFY(window_ != nullptr);
    show_window(*window_);
  }

  void cleanup() { discard_window(window_, prompts_); }

  void overlayShowsTheChosenClassOnFreeCellsOnly() {
    QVERIFY(window_->wait_for_visibility(60000));
    QCOMPARE(runner()->source(), VisibilityRunner::Source::kBuilt);  // no cache file yet
    QVERIFY(window_->scene()->visibility_overlay().isNull());
    panel()->set_current_class("table");
    panel()->set_overlay_shown(true);
    const QImage table = window_->scene()->visibility_overlay();
    QVERIFY(!table.isNull());
    const OccupancyGrid& grid = doc()->level().floor_plan.grid;
    QCOMPARE(table.size(), QSize(grid.width_px(), grid.height_px()));
    const Eigen::Vector2i near = grid.world_to_cell(kLeftRoom);
    QVERIFY(qAlpha(table.pixel(near.x(), near.y())) > 0);           // beside the table
    QCOMPARE(qAlpha(table.pixel(0, 0)), 0);                         // the outer wall sees nothing
    const Eigen::Vector2i corner = grid.world_to_cell({3.5, 0.3});  // right room, behind the wall
    QCOMPARE(qAlpha(table.pixel(corner.x(), corner.y())), 0);
    // Another class: another picture; hiding it removes it.
    panel()->set_current_class("sink");
    QVERIFY(window_->scene()->visibility_overlay() != table);
    panel()->set_overlay_shown(false);
    QVERIFY(window_->scene()->visibility_overlay().isNull());
  }

  void editsUpdateIncrementallyAndMatchAFullRebuild() {
    QVERIFY(window_->wait_for_visibility(60000));
    // Draw a sink in the left room with the Draw object tool.
    window_->palette()->set_current_class("sink");
    QTest::keyClick(window_->view(), Qt::Key_O);
    drag(window_->view(), {0.5, 0.4}, {0.9, 0.7});
    QCOMPARE(doc()->level().objects.size(), size_t{5});
    QVERIFY(!runner()->up_to_date());
    QVERIFY(runner()->status_text().startsWith("Stale"));
    verify_equals_full_build();
    QCOMPARE(runner()->source(), VisibilityRunner::Source::kIncremental);
    QVERIFY(runner()->status_text().startsWith("Up to date"));
    const int sink_index = doc()->map().class_index("sink");
    const Eigen::Vector2i near = doc()->level().floor_plan.grid.world_to_cell(kLeftRoom);
    QVERIFY(runner()->map()->any_visible(near.x(), near.y(), sink_index));

    // Move the table through the document's undo stack, then undo both edits.
    const Object table = *doc()->level().find_object(kTable);
    Rect moved = table.rect;
    moved.x_min_m += 3.5;
    moved.x_max_m += 3.5;
    doc()->undo_stack()->push(
        new ChangeObjectRects(doc(), 0, {{kTable, table.rect, moved}}, ChangeObjectRects::Kind::kMove));
    verify_equals_full_build();
    QCOMPARE(runner()->source(), VisibilityRunner::Source::kIncremental);
    doc()->undo_stack()->undo();
    doc()->undo_stack()->undo();
    verify_equals_full_build();
    QVERIFY(!runner()->map()->any_visible(near.x(), near.y(), sink_index));  // the sink is behind the wall
  }

  void seeFromHereListsTheObjectsInSight() {
    QVERIFY(window_->wait_for_visibility(60000));
    auto* button = panel()->findChild<QPushButton*>("seeFromHere");
    QTest::mouseClick(button, Qt::LeftButton);
    QVERIFY(button->isChecked());
    click(window_->view(), kLeftRoom);
    std::set<int> ids;
    for (const VisibleObject& o : panel()->visible_objects()) ids.insert(o.object_id);
    QVERIFY(ids.count(kTable) == 1);
    QVERIFY(ids.count(kSink) == 0);  // behind the wall
    auto* list = panel()->findChild<QTreeWidget*>("visibleObjects");
    QCOMPARE(list->topLevelItemCount(), static_cast<int>(ids.size()));
    QVERIFY(window_->scene()->ray_count() > 0);
    // The tool does not edit the map.
    QCOMPARE(doc()->undo_stack()->count(), 0);
  }

  void aMatchingCacheFileBesideTheMapIsReadInsteadOfBuilt() {
    QVERIFY(window_->wait_for_visibility(60000));
    const fs::path cache = default_visibility_cache_path(map_path_);
    QVERIFY(!fs::exists(cache));  // the editor does not write one
    save_visibility_cache(cache, build_all_levels(doc()->map(), runner()->config()));
    QVERIFY(window_->open_map(map_path_));
    QVERIFY(window_->wait_for_visibility(60000));
    QCOMPARE(runner()->source(), VisibilityRunner::Source::kCache);
    QVERIFY(runner()->up_to_date());
    QVERIFY(runner()->rebuilt_because().isEmpty());
    verify_equals_full_build();
  }

  void aCacheOfOtherObjectsIsNotUsed() {
    QVERIFY(window_->wait_for_visibility(60000));
    SemanticMap other = doc()->map();
    other.levels[0].objects.pop_back();
    save_visibility_cache(default_visibility_cache_path(map_path_),
                          build_all_levels(other, runner()->config()));
    QVERIFY(window_->open_map(map_path_));
    QVERIFY(window_->wait_for_visibility(60000));
    QCOMPARE(runner()->source(), VisibilityRunner::Source::kBuilt);
    QVERIFY(runner()->rebuilt_because().contains("objects changed"));
    verify_equals_full_build();
  }
};

QTEST_MAIN(TestVisibility)
#include "test_visibility.moc"
