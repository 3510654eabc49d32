#pragma once

#include <QMainWindow>

namespace floorcue::editor {

// The editor's main window. The full editor (issue 7) grows from here.
class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
};

}  // namespace floorcue::editor
