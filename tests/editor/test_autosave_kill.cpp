// The editor's autosave survives a real kill: a helper process (autosave_kill_helper) edits a map
// with the editor's window and commands, autosave writes on its timer, the process is SIGKILLed,
// and the next start finds the last state among the recoveries; the map itself is unchanged.
#include <QElapsedTimer>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>

#include "core/map/native_format.hpp"
#include "editor/app/file_controller.hpp"
#include "editor/document/autosave.hpp"
#include "editor/document/map_document.hpp"
#include "editor_test_support.hpp"

using namespace floorcue;
using namespace floorcue::editor;
using namespace floorcue::editor::test;
namespace fs = std::filesystem;

class TestAutosaveKill : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir home_;  // HOME and XDG_DATA_HOME of both processes: never the user's own

 private Q_SLOTS:
  void initTestCase() {
    QVERIFY(home_.isValid());
    qputenv("HOME", home_.path().toUtf8());
    qputenv("XDG_DATA_HOME", (home_.path() + "/share").toUtf8());
    QApplication::setApplicationName("floorcue-editor");
    QApplication::setOrganizationName("floorcue");
    QVERIFY(Autosave::folder().string().starts_with(home_.path().toStdString()));
  }

  void lastEditIsRecoveredAfterTheEditorIsKilled() {
    QTemporaryDir maps;
    const fs::path map_path = copy_test_map("small-office", maps);
    const QByteArray original = file_bytes(map_path);
    QVERIFY(!Autosave::find_recovery(map_path));

    QProcess editor;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("HOME", home_.path());
    env.insert("XDG_DATA_HOME", home_.path() + "/share");
    env.insert("QT_QPA_PLATFORM", "offscreen");
    editor.setProcessEnvironment(env);
    editor.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    editor.start(FLOORCUE_AUTOSAVE_KILL_HELPER,
                 {QString::fromStdString(map_path.string()), "First edit", "Last edit before the kill"});
    QVERIFY(editor.waitForStarted(60000));
    QByteArray out;
    // Wait for the ready line, however slow the machine: no sleeps, a generous limit.
    QElapsedTimer waited;
    waited.start();
    while (!out.contains('\n') && editor.state() == QProcess::Running && waited.elapsed() < 240000) {
      editor.waitForReadyRead(10000);
      out += editor.readAllStandardOutput();
    }
    QVERIFY2(out.startsWith("ready "), out.constData());
    editor.kill();  // SIGKILL: no destructor, no event loop, no clean-up runs
    QVERIFY(editor.waitForFinished(60000));
    QCOMPARE(editor.exitStatus(), QProcess::CrashExit);

    const std::optional<RecoveryCandidate> found = Autosave::find_recovery(map_path);
    QVERIFY(found.has_value());
    QCOMPARE(QString::fromStdString(found->autosave.string()), QString::fromUtf8(out.mid(6).trimmed()));
    const SemanticMap kept = load_semantic_map(found->autosave, {false});
    QCOMPARE(kept.levels[0].find_room(1)->name, std::string("Last edit before the kill"));
    QCOMPARE(file_bytes(map_path), original);  // the user's file was never touched

    // The next start offers the copy and opens the last state.
    auto window = std::make_unique<MainWindow>();
    auto scripted = std::make_unique<ScriptedPrompts>();
    ScriptedPrompts* prompts = scripted.get();
    prompts->recover = true;
    window->set_prompts(std::move(scripted));
    QVERIFY(window->open_map(map_path));
    QCOMPARE(prompts->recover_questions, 1);
    QCOMPARE(window->document()->level().find_room(1)->name, std::string("Last edit before the kill"));
    QVERIFY(window->document()->is_modified());
    discard_window(window, prompts);
  }
};

QTEST_MAIN(TestAutosaveKill)
#include "test_autosave_kill.moc"
