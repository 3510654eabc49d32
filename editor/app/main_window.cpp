#include "editor/app/main_window.hpp"

#include <QLabel>
#include <QStatusBar>

namespace floorcue::editor {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle("floorcue-editor");
  auto* placeholder = new QLabel(tr("Open a map with File > Open"), this);
  placeholder->setAlignment(Qt::AlignCenter);
  setCentralWidget(placeholder);
  statusBar()->showMessage(tr("Ready"));
  resize(1024, 768);
}

}  // namespace floorcue::editor
