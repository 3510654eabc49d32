#pragma once

#include <QWidget>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;

namespace floorcue::editor {

class MapDocument;

// The selected sign's properties: its text (empty = its room's name, shown as the
// placeholder), its room and its facing in degrees. Each edit is one undo command.
class SignPanel final : public QWidget {
  Q_OBJECT

 public:
  explicit SignPanel(QWidget* parent = nullptr);

  void set_document(MapDocument* document);

 private:
  void rebuild_rooms();
  void show_selected();
  void commit_text();
  void commit_room(int index);
  void commit_facing();

  MapDocument* document_ = nullptr;
  QLineEdit* text_;
  QComboBox* room_;
  QDoubleSpinBox* facing_;
  QLabel* details_;
  bool updating_ = false;
};

}  // namespace floorcue::editor
