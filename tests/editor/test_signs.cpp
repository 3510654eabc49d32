// Signs in the editor (issue 28): the commands that place, move, edit and delete them do and
// undo exactly; the "Place sign" tool and dragging snap them onto walls; "Place door signs" is
// one step; a saved map keeps its signs.
#include <cmath>
#include <numbers>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QUndoStack>

#include "core/lint/lint.hpp"
#include "core/map/native_format.hpp"
#include "core/signs/sign_reading.hpp"
#include "editor/commands/sign_commands.hpp"
#include "editor/document/lint_runner.hpp"
#include "editor/document/map_document.hpp"
#include "editor/view/map_scene.hpp"
#include "editor/widgets/sign_panel.hpp"
#include "editor_test_support.hpp"

using namespace floorcue;
using namespace floorcue::editor;
using namespace floorcue::editor::test;

namespace {

namespace fs = std::filesystem;

const fs::path kDemoOffice = fs::path(FLOORCUE_SOURCE_DIR) / "maps/demo-office";

// maps/demo-office copied into `dir` (its floor plan with it); with `strip_signs` saved without
// its signs. Returns the copy's map file.
fs::path copy_demo_office(const QTemporaryDir& dir, bool strip_signs) {
  const fs::path to(dir.path().toStdString());
  for (const char* f : {"demo-office.floorcue.json", "demo-office.png", "demo-office.yaml"}) {
    fs::copy_file(kDemoOffice / f, to / f);
  }
  const fs::path map = to / "demo-office.floorcue.json";
  if (strip_signs) {
    SemanticMap m = load_semantic_map(map);
    for (Level& level : m.levels) level.signs.clear();
    save_semantic_map(m, map);
  }
  return map;
}

std::vector<std::string> sign_findings(const SemanticMap& map, int sign_id) {
  std::vector<std::string> rules;
  const std::string label = "sign " + std::to_string(sign_id) + " (";
  for (const Diagnostic& d : lint_map(map, LintConfig{}).findings) {
    if (d.rule.starts_with("FC70") && d.message.find(label) != std::string::npos) rules.push_back(d.rule);
  }
  return rules;
}

}  // namespace

class TestSigns : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<QTemporaryDir> dir_;
  std::unique_ptr<MainWindow> window_;
  ScriptedPrompts* prompts_ = nullptr;

  MapDocument* doc() const { return window_->document(); }
  MapView* view() const { return window_->view(); }
  std::string canonical() const { return to_canonical_text(doc()->map()); }
  const Sign* sign(int id) const { return doc()->level().find_sign(id); }

  void open(bool strip_signs) {
    const fs::path map = copy_demo_office(*dir_, strip_signs);
    window_ = open_window(map, prompts_);
    QVERIFY(window_ != nullptr);
    show_window(*window_);
  }

  // Pushes `command`, then checks that undo restores the map exactly and redo re-applies it.
  void check_do_undo_redo(QUndoCommand* command, const QString& text) {
    const std::string before = canonical();
    QCOMPARE(command->text(), text);
    doc()->undo_stack()->push(command);
    const std::string after = canonical();
    QVERIFY(after != before);
    doc()->undo_stack()->undo();
    QCOMPARE(canonical(), before);
    doc()->undo_stack()->redo();
    QCOMPARE(canonical(), after);
  }

 private Q_SLOTS:
  void init() {
    QStandardPaths::setTestModeEnabled(true);
    dir_ = std::make_unique<QTemporaryDir>();
    QVERIFY(dir_->isValid());
  }

  void cleanup() { discard_window(window_, prompts_); }

  void eachCommandDoesUndoesAndRedoesExactly() {
    open(false);
    const int level = doc()->level_index();
    Sign exit{9, -1, "Exit", {0.5, 6.3}, 0.0};
    check_do_undo_redo(new AddSigns(doc(), level, {exit}), "Add sign 9 \u201cExit\u201d");
    QVERIFY(*sign(9) == exit);

    check_do_undo_redo(new RemoveSigns(doc(), level, {3, 42}), "Delete sign 3 \u201cKitchen\u201d");
    QVERIFY(sign(3) == nullptr);
    QCOMPARE(doc()->level().signs.size(), size_t{8});

    check_do_undo_redo(new MoveSign(doc(), level, 2, {4.9, 7.3}, -1.5), "Move sign 2 \u201cOffice 102\u201d");
    QVERIFY(sign(2)->position == Point2(4.9, 7.3));
    QCOMPARE(sign(2)->facing_rad, -1.5);
    QCOMPARE(sign(2)->room_id, 3);  // a move keeps what the sign says

    check_do_undo_redo(new MoveSign(doc(), level, 2, sign(2)->position, 0.5),
                       "Turn sign 2 \u201cOffice 102\u201d");

    check_do_undo_redo(new ChangeSignText(doc(), level, 4, "Office 103 (Dr. Li)"),
                       "Set text of sign 4 \u201cOffice 103\u201d to \u201cOffice 103 (Dr. Li)\u201d");
    QCOMPARE(doc()->level().sign_text(*sign(4)), std::string("Office 103 (Dr. Li)"));
    check_do_undo_redo(new ChangeSignText(doc(), level, 4, ""),
                       "Show the room's name on sign 4 \u201cOffice 103 (Dr. Li)\u201d");
    QCOMPARE(doc()->level().sign_text(*sign(4)), std::string("Office 103"));

    check_do_undo_redo(new ChangeSignRoom(doc(), level, 5, 7),
                       "Set room of sign 5 \u201cOffice 104\u201d to room 7 \u201cMeeting room\u201d");
    QCOMPARE(doc()->level().sign_text(*sign(5)), std::string("Meeting room"));
    check_do_undo_redo(new ChangeSignRoom(doc(), level, 5, -1),
                       "Set room of sign 5 \u201cMeeting room\u201d to none");
    QCOMPARE(sign(5)->room_id, -1);
  }

  void removingTheSelectedSignDeselectsItAndDeleteKeyRemovesIt() {
    open(false);
    doc()->set_selected_sign(6);
    QCOMPARE(doc()->selected_sign(), 6);
    QVERIFY(doc()->selected_objects().empty());
    const std::string before = canonical();
    QTest::keyClick(view(), Qt::Key_Delete);
    QVERIFY(sign(6) == nullptr);
    QCOMPARE(doc()->selected_sign(), -1);
    QCOMPARE(doc()->undo_stack()->count(), 1);
    doc()->undo_stack()->undo();
    QCOMPARE(canonical(), before);
  }

  void clickingASignsLintFindingSelectsAndFramesTheSign() {
    open(false);
    doc()->set_selected_room(2);
    // Sign 6 moved off its wall into the middle of a room: FC703.
    doc()->undo_stack()->push(new MoveSign(doc(), doc()->level_index(), 6, {6.3, 3.0}, 0.0));
    QVERIFY(window_->wait_for_lint(60000));
    const Diagnostics& findings = window_->lint_runner()->report().findings;
    int row = -1;
    for (size_t i = 0; i < findings.size(); ++i) {
      if (findings[i].rule == "FC703" && findings[i].message.find("sign 6 (") != std::string::npos)
        row = static_cast<int>(i);
    }
    QVERIFY(row >= 0);
    click_lint_row(*window_, row);
    QCOMPARE(doc()->selected_sign(), 6);
    QCOMPARE(doc()->selected_room(), -1);
    QVERIFY(doc()->selected_objects().empty());
    QVERIFY(view()->mapToScene(view()->viewport()->rect()).boundingRect().contains(to_scene(Point2{6.3, 3.0})));
  }

  void placeSignToolSnapsToTheWallAndNamesTheRoomClicked() {
    open(false);
    QTest::keyClick(view(), Qt::Key_T);
    // In the corridor, 0.25 m below its north wall (whose face is y = 7.3), between two doors.
    click(view(), {2.5, 7.05});
    const Sign* placed = sign(9);
    QVERIFY(placed != nullptr);
    QVERIFY2(std::abs(placed->position.x() - 2.5) < 0.05, QByteArray::number(placed->position.x()));
    QVERIFY2(std::abs(placed->position.y() - 7.3) < 1e-9, QByteArray::number(placed->position.y(), 'g', 17));
    QCOMPARE(placed->facing_rad, -std::numbers::pi / 2);  // away from the wall, towards the click
    QCOMPARE(placed->room_id, 1);                         // the corridor
    QCOMPARE(doc()->selected_sign(), 9);
    // Where lint wants it: a wall behind, free floor in front, readable.
    QVERIFY(sign_findings(doc()->map(), 9).empty());

    // Far from every wall: nothing is placed.
    click(view(), {2.5, 6.3});
    QCOMPARE(doc()->level().signs.size(), size_t{9});
    QCOMPARE(doc()->undo_stack()->count(), 1);
  }

  void draggingASignMovesItAlongItsWallInOneStep() {
    open(false);
    const std::string before = canonical();
    // Grab sign 1 (on the corridor's north wall at x = 1.85) by its arrow and drag it 1 m east.
    drag(view(), {1.85, 7.1}, {2.85, 7.1});
    QCOMPARE(doc()->selected_sign(), 1);
    QCOMPARE(doc()->undo_stack()->count(), 1);
    QCOMPARE(doc()->undo_stack()->text(0), QString("Move sign 1 \u201cOffice 101\u201d"));
    QVERIFY2(std::abs(sign(1)->position.x() - 2.85) < 0.05, QByteArray::number(sign(1)->position.x()));
    QVERIFY(std::abs(sign(1)->position.y() - 7.3) < 1e-9);  // on the wall's face, not beside it
    QCOMPARE(sign(1)->facing_rad, -std::numbers::pi / 2);
    QVERIFY(sign_findings(doc()->map(), 1).empty());
    doc()->undo_stack()->undo();
    QCOMPARE(canonical(), before);
  }

  void panelEditsTextRoomAndFacingThroughCommands() {
    open(false);
    doc()->set_selected_sign(1);
    auto* text = window_->sign_panel()->findChild<QLineEdit*>("signText");
    auto* room = window_->sign_panel()->findChild<QComboBox*>("signRoom");
    auto* facing = window_->sign_panel()->findChild<QDoubleSpinBox*>("signFacing");
    QVERIFY(text != nullptr && room != nullptr && facing != nullptr);
    QCOMPARE(text->text(), QString());
    QCOMPARE(text->placeholderText(), QString("Office 101"));
    QCOMPARE(room->currentData().toInt(), 2);
    QCOMPARE(facing->value(), -90.0);

    text->setFocus();
    QTest::keyClicks(text, "Lab 1");
    QTest::keyClick(text, Qt::Key_Return);
    QCOMPARE(sign(1)->text, std::string("Lab 1"));

    const int none = room->findData(-1);
    QVERIFY(none >= 0);
    room->setCurrentIndex(none);
    emit room->activated(none);
    QCOMPARE(sign(1)->room_id, -1);

    facing->setFocus();
    facing->selectAll();
    QTest::keyClicks(facing, "45");
    QTest::keyClick(facing, Qt::Key_Return);
    QVERIFY(std::abs(sign(1)->facing_rad - std::numbers::pi / 4) < 1e-12);

    QCOMPARE(doc()->undo_stack()->count(), 3);
    doc()->undo_stack()->undo();
    QCOMPARE(facing->value(), -90.0);  // the panel follows undo
    doc()->undo_stack()->undo();
    doc()->undo_stack()->undo();
    QCOMPARE(sign(1)->text, std::string());
    QCOMPARE(text->text(), QString());
    QCOMPARE(sign(1)->room_id, 2);
  }

  void selectedSignShowsWhereItCanBeReadFrom() {
    open(false);
    QVERIFY(window_->scene()->readable_overlay().isNull());
    doc()->set_selected_sign(7);
    const QImage overlay = window_->scene()->readable_overlay();
    QVERIFY(!overlay.isNull());
    const OccupancyGrid& grid = doc()->level().floor_plan.grid;
    const std::vector<size_t> cells = readable_cells(grid, *sign(7), SignReadingConfig{});
    QVERIFY(cells.size() > 100);
    size_t shown = 0;
    for (int row = 0; row < overlay.height(); ++row) {
      for (int col = 0; col < overlay.width(); ++col) shown += qAlpha(overlay.pixel(col, row)) > 0 ? 1 : 0;
    }
    QCOMPARE(shown, cells.size());
    const size_t first = cells.front();
    const auto width = static_cast<size_t>(grid.width_px());
    QVERIFY(qAlpha(overlay.pixel(static_cast<int>(first % width), static_cast<int>(first / width))) > 0);
    doc()->set_selected_objects({});
    QVERIFY(window_->scene()->readable_overlay().isNull());
  }

  void placeDoorSignsAddsTheDemoOfficesEightSignsInOneStep() {
    open(true);
    const std::string stripped = canonical();
    QVERIFY(doc()->level().signs.empty());
    const std::string expected =
        to_canonical_text(load_semantic_map(kDemoOffice / "demo-office.floorcue.json"));
    QAction* action = window_->findChild<QAction*>("actionPlaceDoorSigns");
    QVERIFY(action != nullptr && action->isEnabled());
    action->trigger();
    QCOMPARE(doc()->level().signs.size(), size_t{8});
    QCOMPARE(canonical(), expected);
    QCOMPARE(doc()->undo_stack()->count(), 1);
    QCOMPARE(doc()->undo_stack()->text(0), QString("Place 8 door signs"));
    QCOMPARE(prompts_->errors, QStringList());
    doc()->undo_stack()->undo();
    QCOMPARE(canonical(), stripped);
    doc()->undo_stack()->redo();
    QCOMPARE(canonical(), expected);

    // Run again: every named room has its sign, so nothing is added.
    action->trigger();
    QCOMPARE(doc()->undo_stack()->count(), 1);
  }

  void savedMapRoundTripsItsSigns() {
    open(false);
    const int level = doc()->level_index();
    doc()->undo_stack()->push(new AddSigns(doc(), level, {Sign{9, -1, "Exit", {-0.3, 6.3}, 0.0}}));
    doc()->undo_stack()->push(new ChangeSignText(doc(), level, 2, "Office 102 \u2014 Printer"));
    doc()->undo_stack()->push(new MoveSign(doc(), level, 3, {8.7, 7.3}, -1.570796));
    const fs::path saved = fs::path(dir_->path().toStdString()) / "saved.floorcue.json";
    doc()->save(saved);
    const SemanticMap reloaded = load_semantic_map(saved);
    QVERIFY(reloaded.levels.at(0).signs == doc()->level().signs);
    QCOMPARE(to_canonical_text(reloaded), canonical());
    QCOMPARE(reloaded.levels.at(0).find_sign(9)->text, std::string("Exit"));
  }
};

QTEST_MAIN(TestSigns)
#include "test_signs.moc"
