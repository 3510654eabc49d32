#include <QApplication>

#include "editor/app/main_window.hpp"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName("floorcue-editor");
  floorcue::editor::MainWindow window;
  window.show();
  return QApplication::exec();
}
