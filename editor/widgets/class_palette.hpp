#pragma once

#include <string>

#include <QWidget>

class QCheckBox;
class QListWidget;
class QListWidgetItem;

namespace floorcue::editor {

class MapDocument;
class MapScene;

// The classes of the map with their colours (as MAPhisto's palette): the selected class is
// the one new objects get; each class's check box shows or hides its objects; All / None.
// "LiDAR obstacle" below the list shows and sets (undoably) whether the selected class's
// objects go into the beam-end model's distance transform.
class ClassPalette final : public QWidget {
  Q_OBJECT

 public:
  explicit ClassPalette(QWidget* parent = nullptr);

  void set_document(MapDocument* document, MapScene* scene);
  [[nodiscard]] std::string current_class() const;
  void set_current_class(const std::string& class_name);
  void set_all_visible(bool visible);

 Q_SIGNALS:
  void currentClassChanged(const std::string& class_name);

 private:
  void rebuild();
  void on_item_changed(QListWidgetItem* item);
  void update_obstacle_box();
  void on_obstacle_toggled(bool checked);

  MapDocument* document_ = nullptr;
  MapScene* scene_ = nullptr;
  QListWidget* list_;
  QCheckBox* obstacle_;
  bool updating_ = false;
};

}  // namespace floorcue::editor
