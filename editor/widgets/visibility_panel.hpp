#pragma once

#include <optional>
#include <string>
#include <vector>

#include <QWidget>

#include "core/map/geometry.hpp"
#include "core/visibility/object_visibility.hpp"

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QTreeWidget;

namespace floorcue::editor {

class MapDocument;
class MapScene;
class VisibilityRunner;

// The Visibility dock (issue 7): a class chooser and a toggle for the heat map of how many
// bearing bins see that class from each free cell, the state of the visibility map (up to date
// or stale, from the cache or built), and "see from here": the objects visible from a picked
// point, with their rays drawn on the map. Display only: it never edits the map.
class VisibilityPanel final : public QWidget {
  Q_OBJECT

 public:
  explicit VisibilityPanel(VisibilityRunner* runner, QWidget* parent = nullptr);

  void set_document(MapDocument* document, MapScene* scene);
  [[nodiscard]] std::string current_class() const;
  void set_current_class(const std::string& name);
  void set_overlay_shown(bool shown);
  [[nodiscard]] QPushButton* see_from_here_button() const { return see_button_; }
  // Shows what is visible from `world` (and keeps it up to date with later edits).
  void show_from(const Point2& world);
  [[nodiscard]] const std::vector<VisibleObject>& visible_objects() const { return visible_; }

 private:
  void fill_classes();
  void refresh_overlay();
  void refresh_from_here();

  VisibilityRunner* runner_;
  MapDocument* document_ = nullptr;
  MapScene* scene_ = nullptr;
  QComboBox* class_combo_;
  QCheckBox* overlay_check_;
  QLabel* status_;
  QPushButton* see_button_;
  QLabel* here_label_;
  QTreeWidget* objects_;
  std::optional<Point2> from_;
  std::vector<VisibleObject> visible_;
};

}  // namespace floorcue::editor
