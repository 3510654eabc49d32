#pragma once

#include <QWidget>

class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;

namespace floorcue::editor {

class MapDocument;

// The rooms of the current level: pick one, edit its name and category (each edit one undo
// command), edit the category list.
class RoomPanel final : public QWidget {
  Q_OBJECT

 public:
  explicit RoomPanel(QWidget* parent = nullptr);

  void set_document(MapDocument* document);
  // The buttons for room-wide operations, so the main window can connect them.
  [[nodiscard]] QPushButton* segment_button() const { return segment_button_; }
  // Automatic segmentation needs core/map/room_segmentation; the button is off without it.
  void set_segmentation_available(bool available);

 public Q_SLOTS:
  void edit_categories();

 private:
  void rebuild_list();
  void rebuild_categories();
  void show_selected();
  void commit_name();
  void commit_category(int index);

  MapDocument* document_ = nullptr;
  QListWidget* list_;
  QLineEdit* name_;
  QComboBox* category_;
  QLabel* details_;
  QPushButton* segment_button_;
  bool updating_ = false;
  bool segmentation_available_ = false;
};

}  // namespace floorcue::editor
