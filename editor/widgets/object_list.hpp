#pragma once

#include <QWidget>

#include "core/map/semantic_map.hpp"

class QComboBox;
class QLineEdit;
class QListWidget;

namespace floorcue::editor {

class MapDocument;

// The objects of one room (or all, or those in no room), filtered by a text that matches the
// class name or the id. Selecting rows selects the objects; double-clicking frames one.
// Membership is geometric (the paper's maps do not store it): an object belongs to the room
// that contains its centre.
class ObjectList final : public QWidget {
  Q_OBJECT

 public:
  explicit ObjectList(QWidget* parent = nullptr);

  void set_document(MapDocument* document);
  void set_filter_text(const QString& text);
  [[nodiscard]] int row_count() const;

 Q_SIGNALS:
  void frameRequested(const Rect& world);

 private:
  static constexpr int kAllRooms = -2;
  static constexpr int kNoRoom = -1;

  void rebuild_rooms();
  void rebuild();
  void show_selection();
  void push_selection();
  [[nodiscard]] bool matches(const Object& object) const;

  MapDocument* document_ = nullptr;
  QComboBox* room_;
  QLineEdit* filter_;
  QListWidget* list_;
  bool updating_ = false;
};

}  // namespace floorcue::editor
