#pragma once

// Helpers shared by the editor's QtTest binaries: scripted answers to the editor's questions,
// temporary copies of test maps, and real mouse gestures on the map view.

#include <cmath>
#include <filesystem>
#include <memory>
#include <string>

#include <QApplication>
#include <QTemporaryDir>
#include <QTreeWidget>
#include <QtTest/QtTest>

#include "editor/app/main_window.hpp"
#include "editor/app/user_prompts.hpp"
#include "editor/view/map_view.hpp"
#include "editor/widgets/lint_panel.hpp"
#include "editor/view/scene_coords.hpp"

namespace floorcue::editor::test {

inline std::filesystem::path editor_data_dir() {
  return std::filesystem::path(FLOORCUE_TEST_DATA_DIR) / "editor";
}

// Answers the editor's questions from a script and records what it was told.
class ScriptedPrompts final : public UserPrompts {
 public:
  SaveChoice save_choice = SaveChoice::kCancel;
  bool overwrite = false;
  bool recover = false;
  bool confirm = false;
  int confirm_questions = 0;
  QStringList notes;
  std::optional<std::filesystem::path> save_path;
  int save_questions = 0;
  int overwrite_questions = 0;
  int recover_questions = 0;
  QStringList errors;

  SaveChoice ask_save_changes(QWidget*, const QString&) override {
    ++save_questions;
    return save_choice;
  }
  bool ask_overwrite_changed(QWidget*, const QString&, const QDateTime&) override {
    ++overwrite_questions;
    return overwrite;
  }
  bool ask_recover(QWidget*, const QString&, const QDateTime&) override {
    ++recover_questions;
    return recover;
  }
  void show_error(QWidget*, const QString& title, const QString& message) override {
    errors << title + ": " + message;
  }
  bool ask_confirm(QWidget*, const QString&, const QString&) override {
    ++confirm_questions;
    return confirm;
  }
  void show_notes(QWidget*, const QString& title, const QString& message) override {
    notes << title + ": " + message;
  }
  std::optional<std::filesystem::path> ask_open_path(QWidget*, const QString&, const QString&) override {
    return std::nullopt;
  }
  std::optional<std::filesystem::path> ask_save_path(QWidget*, const QString&, const QString&,
                                                     const QString&) override {
    return save_path;
  }
  std::optional<std::filesystem::path> ask_folder(QWidget*, const QString&) override { return std::nullopt; }
};

// Copies every file of tests/data/editor/<name>/ into `dir` and returns the .floorcue.json.
inline std::filesystem::path copy_test_map(const std::string& name, const QTemporaryDir& dir) {
  namespace fs = std::filesystem;
  fs::path map;
  for (const fs::directory_entry& e : fs::directory_iterator(editor_data_dir() / name)) {
    const fs::path to = fs::path(dir.path().toStdString()) / e.path().filename();
    fs::copy_file(e.path(), to);
    if (to.string().ends_with(".floorcue.json") && !to.filename().string().starts_with("expected")) map = to;
  }
  return map;
}

inline QByteArray file_bytes(const std::filesystem::path& path) {
  QFile f(QString::fromStdString(path.string()));
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// A window of a fixed size showing `map`, active so that shortcuts reach it.
inline void show_window(MainWindow& window) {
  window.resize(1200, 800);
  window.show();
  QVERIFY(QTest::qWaitForWindowExposed(&window));
  window.activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(&window));
  window.view()->fit_to_window();
  window.view()->setFocus();
}

// A main window that answers its questions from a script (`prompts` is set to it) with `map`
// open; nullptr when the map cannot be opened.
inline std::unique_ptr<MainWindow> open_window(const std::filesystem::path& map, ScriptedPrompts*& prompts) {
  auto window = std::make_unique<MainWindow>();
  auto scripted = std::make_unique<ScriptedPrompts>();
  prompts = scripted.get();
  window->set_prompts(std::move(scripted));
  if (!window->open_map(map)) return nullptr;
  return window;
}

// Closes the window, discarding unsaved changes.
inline void discard_window(std::unique_ptr<MainWindow>& window, ScriptedPrompts* prompts) {
  if (prompts != nullptr) prompts->save_choice = UserPrompts::SaveChoice::kDiscard;
  window.reset();
}

// Viewport pixel showing world point `p`.
inline QPoint px(const MapView* view, const Point2& p) { return view->mapFromScene(to_scene(p)); }

// A left-button drag from `from` to `to` (world metres) with intermediate moves, as a hand would.
inline void drag(MapView* view, const Point2& from, const Point2& to, Qt::KeyboardModifiers mods = {}) {
  QWidget* viewport = view->viewport();
  const QPoint a = px(view, from);
  const QPoint b = px(view, to);
  QTest::mousePress(viewport, Qt::LeftButton, mods, a);
  for (int i = 1; i <= 4; ++i) QTest::mouseMove(viewport, a + (b - a) * i / 4);
  QTest::mouseRelease(viewport, Qt::LeftButton, mods, b);
}

// Rectangles equal to a nanometre (coordinates come from sums of doubles).
inline bool same_rect(const Rect& a, const Rect& b) {
  return std::abs(a.x_min_m - b.x_min_m) < 1e-9 && std::abs(a.y_min_m - b.y_min_m) < 1e-9 &&
         std::abs(a.x_max_m - b.x_max_m) < 1e-9 && std::abs(a.y_max_m - b.y_max_m) < 1e-9;
}

inline QByteArray describe(const Rect& r) {
  return QStringLiteral("[%1, %2, %3, %4]")
      .arg(r.x_min_m)
      .arg(r.y_min_m)
      .arg(r.x_max_m)
      .arg(r.y_max_m)
      .toUtf8();
}

#define FC_COMPARE_RECT(actual, expected)                                         \
  QVERIFY2(::floorcue::editor::test::same_rect((actual), (expected)),             \
           ("got " + ::floorcue::editor::test::describe(actual) + ", expected " + \
            ::floorcue::editor::test::describe(expected))                         \
               .constData())

inline void click(MapView* view, const Point2& at, Qt::KeyboardModifiers mods = {}) {
  QTest::mouseClick(view->viewport(), Qt::LeftButton, mods, px(view, at));
}

// Clicks row `row` of the lint panel's list, as a user would.
inline void click_lint_row(const MainWindow& window, int row) {
  auto* list = window.lint_panel()->findChild<QTreeWidget*>("lintList");
  QTreeWidgetItem* item = list->topLevelItem(row);
  list->scrollToItem(item);
  QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualItemRect(item).center());
}

}  // namespace floorcue::editor::test
