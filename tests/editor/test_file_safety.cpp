// What the editor does with the user's files: nothing is written or lost behind their back.
#include <QMessageBox>
#include <QProcess>
#include <QTimer>
#include <QUndoStack>

#include "core/common/atomic_write.hpp"
#include "core/map/native_format.hpp"
#include "editor/app/file_controller.hpp"
#include "editor/commands/change_room_properties.hpp"
#include "editor/document/autosave.hpp"
#include "editor/document/map_document.hpp"
#include "editor_test_support.hpp"

using namespace floorcue;
using namespace floorcue::editor;
using namespace floorcue::editor::test;
namespace fs = std::filesystem;

namespace {

// Every file in `dir` with its bytes: equal listings mean nothing was written or removed.
std::map<std::string, QByteArray> listing(const fs::path& dir) {
  std::map<std::string, QByteArray> files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files[e.path().string()] = file_bytes(e.path());
  }
  return files;
}

void rename_room(MapDocument* doc, const std::string& name) {
  doc->undo_stack()->push(new RenameRoom(doc, 0, 1, name));
}

}  // namespace

class TestFileSafety : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<QTemporaryDir> dir_;
  fs::path map_path_;

  fs::path dir() const { return dir_->path().toStdString(); }
  std::unique_ptr<MainWindow> window_with(ScriptedPrompts*& prompts) {
    auto window = std::make_unique<MainWindow>();
    auto scripted = std::make_unique<ScriptedPrompts>();
    prompts = scripted.get();
    window->set_prompts(std::move(scripted));
    return window;
  }

 private Q_SLOTS:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void init() {
    dir_ = std::make_unique<QTemporaryDir>();
    QVERIFY(dir_->isValid());
    map_path_ = copy_test_map("small-office", *dir_);
    fs::remove_all(Autosave::folder());
  }

  void malformedFileShowsTheLoaderErrorInADialogAndChangesNothing_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("expected");
    // The schema names the rectangle by JSON pointer and line; truncated JSON by line/column.
    QTest::newRow("wrong rect") << "wrong-rect.floorcue.json"
                                << ":23: /levels/0/objects/1/rect";
    QTest::newRow("truncated") << "truncated.floorcue.json"
                               << "truncated.floorcue.json:";
  }
  void malformedFileShowsTheLoaderErrorInADialogAndChangesNothing() {
    QFETCH(QString, file);
    QFETCH(QString, expected);
    const fs::path bad = dir() / file.toStdString();
    fs::copy_file(editor_data_dir() / "malformed" / bad.filename(), bad);
    MainWindow window;  // the real dialogs
    show_window(window);
    QVERIFY(window.open_map(map_path_));
    MapDocument* before = window.document();
    const auto files_before = listing(dir());

    QString shown;
    QTimer::singleShot(0, [&shown] {
      auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
      if (box != nullptr) {
        shown = box->text();
        box->close();
      }
    });
    QVERIFY(!window.open_map(bad));
    QVERIFY2(shown.contains(expected), qPrintable(shown));
    QVERIFY2(shown.contains(file), qPrintable(shown));
    QCOMPARE(window.document(), before);  // the open map stays, unchanged
    QVERIFY(!window.document()->is_modified());
    QCOMPARE(listing(dir()), files_before);  // nothing written, nothing removed
    QVERIFY(!fs::exists(Autosave::folder()) || fs::is_empty(Autosave::folder()));
  }

  void fileChangedOnDiskIsNotOverwrittenWithoutAsking() {
    ScriptedPrompts* prompts = nullptr;
    auto window = window_with(prompts);
    QVERIFY(window->open_map(map_path_));
    rename_room(window->document(), "Edited here");
    // Another program rewrites the file (same size even, so only the hash can tell).
    QByteArray theirs = file_bytes(map_path_);
    theirs.replace("Office A", "Office B");
    write_file_atomic(map_path_, theirs.toStdString());

    prompts->overwrite = false;
    QVERIFY(!window->files()->save());
    QCOMPARE(prompts->overwrite_questions, 1);
    QCOMPARE(file_bytes(map_path_), theirs);
    QVERIFY(window->document()->is_modified());

    prompts->overwrite = true;
    QVERIFY(window->files()->save());
    QCOMPARE(load_semantic_map(map_path_).levels[0].find_room(1)->name, std::string("Edited here"));
    // Our own save is not a change on disk: saving again asks nothing.
    rename_room(window->document(), "Again");
    QVERIFY(window->files()->save());
    QCOMPARE(prompts->overwrite_questions, 2);
  }

  void unsavedChangesAreNeverDroppedWithoutAsking() {
    ScriptedPrompts* prompts = nullptr;
    auto window = window_with(prompts);
    QVERIFY(window->open_map(map_path_));
    show_window(*window);
    rename_room(window->document(), "Unsaved");
    QVERIFY(window->windowTitle().contains("small-office.floorcue.json"));
    QVERIFY(window->isWindowModified());

    prompts->save_choice = UserPrompts::SaveChoice::kCancel;
    QVERIFY(!window->close());  // stays open
    QCOMPARE(prompts->save_questions, 1);
    QCOMPARE(window->document()->level().find_room(1)->name, std::string("Unsaved"));

    prompts->save_choice = UserPrompts::SaveChoice::kSave;
    QVERIFY(window->close());
    QCOMPARE(load_semantic_map(map_path_).levels[0].find_room(1)->name, std::string("Unsaved"));
  }

  void autosaveIsOfferedBackAfterACrash() {
    {
      ScriptedPrompts* prompts = nullptr;
      auto window = window_with(prompts);
      QVERIFY(window->open_map(map_path_));
      rename_room(window->document(), "Before the crash");
      window->files()->autosave()->save_now();
      QVERIFY(fs::exists(window->files()->autosave()->current_file()));
      // The window goes away without closing: what a crash leaves behind.
    }
    const QByteArray on_disk = file_bytes(map_path_);
    ScriptedPrompts* prompts = nullptr;
    auto window = window_with(prompts);
    prompts->recover = true;
    QVERIFY(window->open_map(map_path_));
    QCOMPARE(prompts->recover_questions, 1);
    QCOMPARE(window->document()->level().find_room(1)->name, std::string("Before the crash"));
    QVERIFY(window->document()->is_modified());  // recovered, not yet saved
    QCOMPARE(file_bytes(map_path_), on_disk);    // recovery writes nothing to the map

    QVERIFY(window->files()->save());
    QVERIFY(!Autosave::find_recovery(map_path_));  // a save removes the kept copy
  }

  void declinedRecoveryDeletesTheCopy() {
    {
      ScriptedPrompts* prompts = nullptr;
      auto window = window_with(prompts);
      QVERIFY(window->open_map(map_path_));
      rename_room(window->document(), "Lost on purpose");
      window->files()->autosave()->save_now();
    }
    ScriptedPrompts* prompts = nullptr;
    auto window = window_with(prompts);
    prompts->recover = false;
    QVERIFY(window->open_map(map_path_));
    QCOMPARE(window->document()->level().find_room(1)->name, std::string("Office A"));
    QVERIFY(!Autosave::find_recovery(map_path_));
  }

  void undoingBackToTheSavedStateIsClean() {
    ScriptedPrompts* prompts = nullptr;
    auto window = window_with(prompts);
    QVERIFY(window->open_map(map_path_));
    rename_room(window->document(), "x");
    window->files()->autosave()->save_now();
    QVERIFY(Autosave::find_recovery(map_path_));
    window->document()->undo_stack()->undo();
    QVERIFY(!window->document()->is_modified());
    window->files()->autosave()->save_now();  // nothing unsaved: no copy kept
    QVERIFY(!Autosave::find_recovery(map_path_));
  }

  void screenshotRendersTheWindowAndAMalformedMapFailsCleanly() {
    const QString out = QString::fromStdString((dir() / "shot.png").string());
    QProcess editor;
    editor.start(FLOORCUE_EDITOR_BINARY,
                 {QString::fromStdString(map_path_.string()), "--screenshot", out, "--size", "900x600"});
    QVERIFY(editor.waitForFinished(60000));
    QCOMPARE(editor.exitCode(), 0);
    const QImage image(out);
    QCOMPARE(image.size(), QSize(900, 600));

    const fs::path bad = dir() / "wrong-rect.floorcue.json";
    fs::copy_file(editor_data_dir() / "malformed" / bad.filename(), bad);
    const QString bad_out = QString::fromStdString((dir() / "bad.png").string());
    editor.start(FLOORCUE_EDITOR_BINARY, {QString::fromStdString(bad.string()), "--screenshot", bad_out});
    QVERIFY(editor.waitForFinished(60000));
    QCOMPARE(editor.exitCode(), 2);
    QVERIFY(QString::fromUtf8(editor.readAllStandardError()).contains("/levels/0/objects/1/rect"));
    QVERIFY(!fs::exists(bad_out.toStdString()));
  }
};

QTEST_MAIN(TestFileSafety)
#include "test_file_safety.moc"
