// The editor driven like a user: real mouse and keyboard events on the map view and widgets.
#include <QComboBox>
#include <QLineEdit>
#include <QListWidget>
#include <QUndoStack>

#include "core/map/native_format.hpp"
#include "editor/app/file_controller.hpp"
#include "editor/document/map_document.hpp"
#include "editor/widgets/class_palette.hpp"
#include "editor/widgets/room_panel.hpp"
#include "editor_test_support.hpp"

using namespace floorcue;
using namespace floorcue::editor;
using namespace floorcue::editor::test;

class TestEditSession : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<QTemporaryDir> dir_;
  std::filesystem::path map_path_;
  std::unique_ptr<MainWindow> window_;
  ScriptedPrompts* prompts_ = nullptr;

  MapDocument* doc() const { return window_->document(); }
  MapView* view() const { return window_->view(); }
  void key(int k, Qt::KeyboardModifiers mods = {}) { QTest::keyClick(view(), static_cast<Qt::Key>(k), mods); }
  void choose_class(const QString& name) {
    auto* list = window_->palette()->findChild<QListWidget*>("classList");
    for (int i = 0; i < list->count(); ++i) {
      if (list->item(i)->data(Qt::UserRole).toString() == name) {
        QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(list->item(i)).center());
      }
    }
    QCOMPARE(window_->palette()->current_class(), name.toStdString());
    view()->setFocus();
  }
  const Object* object(int id) const { return doc()->level().find_object(id); }

 private Q_SLOTS:
  void init() {
    QStandardPaths::setTestModeEnabled(true);
    dir_ = std::make_unique<QTemporaryDir>();
    QVERIFY(dir_->isValid());
    map_path_ = copy_test_map("small-office", *dir_);
    window_ = std::make_unique<MainWindow>();
    auto prompts = std::make_unique<ScriptedPrompts>();
    prompts_ = prompts.get();
    window_->set_prompts(std::move(prompts));
    QVERIFY(window_->open_map(map_path_));
    show_window(*window_);
    // Snapping to a 10 cm grid makes mouse positions exact despite whole-pixel events.
    window_->findChild<QAction*>("actionSnap")->setChecked(true);
  }

  void cleanup() {
    prompts_->save_choice = UserPrompts::SaveChoice::kDiscard;
    window_.reset();
  }

  // The scenario of issue 7: draw, move, resize, change class, undo x3, redo, save, reload.
  void drawMoveResizeRetypeUndoRedoSaveMatchesGoldenFile() {
    choose_class("table");
    key(Qt::Key_O);  // draw tool
    drag(view(), {3.5, 1.0}, {4.5, 2.0});
    const int id = 5;  // the smallest unused id
    QVERIFY(object(id) != nullptr);
    QCOMPARE(object(id)->class_name, std::string("table"));
    FC_COMPARE_RECT(object(id)->rect, (Rect{3.5, 1.0, 4.5, 2.0}));
    QCOMPARE(doc()->selected_objects(), std::set<int>{id});

    key(Qt::Key_S);                        // select tool
    drag(view(), {4.0, 1.5}, {4.3, 1.2});  // move by (+0.3, -0.3)
    FC_COMPARE_RECT(object(id)->rect, (Rect{3.8, 0.7, 4.8, 1.7}));

    drag(view(), {4.8, 1.7}, {5.0, 2.0});  // the top-right handle
    FC_COMPARE_RECT(object(id)->rect, (Rect{3.8, 0.7, 5.0, 2.0}));

    choose_class("chair");
    key(Qt::Key_C);  // give the selection the palette's class
    QCOMPARE(object(id)->class_name, std::string("chair"));
    QCOMPARE(doc()->undo_stack()->count(), 4);  // one command per gesture
    QVERIFY(window_->isWindowModified());

    for (int i = 0; i < 3; ++i) key(Qt::Key_Z, Qt::ControlModifier);
    FC_COMPARE_RECT(object(id)->rect, (Rect{3.5, 1.0, 4.5, 2.0}));
    QCOMPARE(object(id)->class_name, std::string("table"));
    key(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    FC_COMPARE_RECT(object(id)->rect, (Rect{3.8, 0.7, 4.8, 1.7}));
    QCOMPARE(object(id)->class_name, std::string("table"));

    key(Qt::Key_S, Qt::ControlModifier);
    QVERIFY(!window_->isWindowModified());
    QVERIFY(prompts_->errors.isEmpty());
    const QByteArray saved = file_bytes(map_path_);
    const QByteArray golden =
        file_bytes(editor_data_dir() / "small-office" / "expected-after-edit.floorcue.json");
    QVERIFY(!golden.isEmpty());
    QCOMPARE(saved, golden);

    // Reload: the file holds exactly the edited map.
    const SemanticMap reloaded = load_semantic_map(map_path_);
    QCOMPARE(reloaded.levels.at(0).objects.size(), size_t{5});
    FC_COMPARE_RECT(reloaded.levels.at(0).find_object(id)->rect, (Rect{3.8, 0.7, 4.8, 1.7}));
    QVERIFY(window_->open_map(map_path_));
    QCOMPARE(doc()->level().objects, reloaded.levels.at(0).objects);
  }

  void renameRoomAndChangeCategoryAreUndoableAndSaved() {
    click(view(), {4.5, 2.8});  // empty floor in room 2 selects the room
    QCOMPARE(doc()->selected_room(), 2);
    auto* name = window_->room_panel()->findChild<QLineEdit*>("roomName");
    QVERIFY(name->isEnabled());
    QTest::mouseClick(name, Qt::LeftButton);
    name->selectAll();
    QTest::keyClicks(name, "Kitchen");
    QTest::keyClick(name, Qt::Key_Return);
    QCOMPARE(doc()->level().find_room(2)->name, std::string("Kitchen"));

    auto* category = window_->room_panel()->findChild<QComboBox*>("roomCategory");
    category->setFocus();
    // (none), office, corridor, kitchen: three steps down.
    for (int i = 0; i < 3; ++i) QTest::keyClick(category, Qt::Key_Down);
    QCOMPARE(doc()->level().find_room(2)->category, std::string("kitchen"));
    QCOMPARE(doc()->undo_stack()->count(), 4);  // rename + three category steps
    QCOMPARE(doc()->undo_stack()->text(0), QString("Rename room 2 to \u201cKitchen\u201d"));

    view()->setFocus();
    key(Qt::Key_S, Qt::ControlModifier);
    const SemanticMap saved = load_semantic_map(map_path_);
    QCOMPARE(saved.levels.at(0).find_room(2)->name, std::string("Kitchen"));
    QCOMPARE(saved.levels.at(0).find_room(2)->category, std::string("kitchen"));
    QCOMPARE(saved.levels.at(0).find_room(1)->name, std::string("Office A"));  // untouched

    for (int i = 0; i < 4; ++i) key(Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(doc()->level().find_room(2)->name, std::string(""));
    QCOMPARE(doc()->level().find_room(2)->category, std::string(""));
    QVERIFY(window_->isWindowModified());
  }

  void deleteAndDuplicateWithRubberBand() {
    key(Qt::Key_S);
    drag(view(), {0.5, 1.2}, {2.5, 2.8});  // around the table only
    QCOMPARE(doc()->selected_objects(), std::set<int>{2});
    key(Qt::Key_D, Qt::ControlModifier);
    QCOMPARE(doc()->level().objects.size(), size_t{5});
    QCOMPARE(doc()->selected_objects(), std::set<int>{5});
    QCOMPARE(object(5)->class_name, std::string("table"));
    key(Qt::Key_Delete);
    QVERIFY(object(5) == nullptr);
    key(Qt::Key_Escape);
    QVERIFY(doc()->selected_objects().empty());
    key(Qt::Key_Z, Qt::ControlModifier);
    QVERIFY(object(5) != nullptr);
  }

  void escapeCancelsADragWithoutACommand() {
    key(Qt::Key_S);
    QWidget* viewport = view()->viewport();
    QTest::mousePress(viewport, Qt::LeftButton, {}, px(view(), {1.5, 2.0}));
    QTest::mouseMove(viewport, px(view(), {2.0, 2.5}));
    QTest::mouseMove(viewport, px(view(), {2.5, 3.0}));
    key(Qt::Key_Escape);
    QTest::mouseRelease(viewport, Qt::LeftButton, {}, px(view(), {2.5, 3.0}));
    FC_COMPARE_RECT(object(2)->rect, (Rect{1, 1.5, 2, 2.5}));
    QCOMPARE(doc()->undo_stack()->count(), 0);
  }
};

QTEST_MAIN(TestEditSession)
#include "test_edit_session.moc"
