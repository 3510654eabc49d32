// Test helper for test_autosave_kill (built only with the tests): the editor's main window opens
// MAP, two renames of room 1 go through the undo stack as the room panel pushes them, autosave
// runs on its own timer, and once the kept copy holds the last edit the helper prints
// "ready <copy>" and waits to be killed.
//   autosave_kill_helper MAP FIRST_NAME LAST_NAME
#include <iostream>

#include <QApplication>
#include <QTimer>
#include <QUndoStack>

#include "editor/app/file_controller.hpp"
#include "editor/app/main_window.hpp"
#include "editor/commands/change_room_properties.hpp"
#include "editor/document/autosave.hpp"
#include "editor/document/map_document.hpp"
#include "editor_test_support.hpp"

using namespace floorcue::editor;

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName("floorcue-editor");  // the editor's data folder
  QApplication::setOrganizationName("floorcue");
  if (argc != 4) {
    std::cerr << "usage: autosave_kill_helper MAP FIRST_NAME LAST_NAME\n";
    return 2;
  }
  MainWindow window;
  window.set_prompts(std::make_unique<test::ScriptedPrompts>());
  if (!window.open_map(argv[1])) return 3;
  Autosave* autosave = window.files()->autosave();
  autosave->set_interval_ms(20);
  MapDocument* doc = window.document();
  doc->undo_stack()->push(new RenameRoom(doc, 0, 1, argv[2]));
  const QByteArray last = QByteArray("\"") + argv[3] + "\"";
  bool last_pushed = false;
  QTimer poll;
  QObject::connect(&poll, &QTimer::timeout, [&] {
    const std::filesystem::path copy = autosave->current_file();
    if (copy.empty()) return;
    if (!last_pushed) {  // the first edit is on disk: make the second one
      doc->undo_stack()->push(new RenameRoom(doc, 0, 1, argv[3]));
      last_pushed = true;
      return;
    }
    if (test::file_bytes(copy).contains(last)) {
      std::cout << "ready " << copy.string() << std::endl;
      poll.stop();
    }
  });
  poll.start(10);
  return QApplication::exec();
}
