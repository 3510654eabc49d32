#pragma once

#include <string>

#include <QKeySequence>
#include <QObject>
#include <QPoint>
#include <QPointF>

#include "core/map/geometry.hpp"

namespace floorcue::editor {

class MapDocument;
class MapScene;
class MapView;

// Settings every tool reads; the main window's toolbar and class palette change them.
struct ToolSettings {
  std::string current_class;  // class of newly drawn objects
  bool snap_to_grid = false;
  double grid_m = 0.1;  // grid spacing in metres when snapping

  // `p` rounded to the grid when snapping is on, unchanged otherwise.
  [[nodiscard]] Point2 snap(const Point2& p) const;
  [[nodiscard]] double snap(double v) const;
};

// What a tool works on. All pointers outlive the tool's activation.
struct ToolContext {
  MapDocument* document = nullptr;
  MapScene* scene = nullptr;
  MapView* view = nullptr;
  const ToolSettings* settings = nullptr;
};

struct ToolMouseEvent {
  Point2 world;    // map-frame metres, not snapped
  QPointF scene;   // scene coordinates
  QPoint view_px;  // viewport pixels (for hit tolerances that should not depend on zoom)
  Qt::MouseButton button = Qt::NoButton;
  Qt::KeyboardModifiers modifiers;
};

// Base of every editing tool (Tiled's AbstractTool). The view forwards mouse events to the
// active tool; a tool previews in the scene while the mouse is down and pushes exactly one
// command onto the document's undo stack when the gesture ends.
class AbstractTool : public QObject {
  Q_OBJECT

 public:
  AbstractTool(QString name, QKeySequence shortcut, QObject* parent = nullptr);

  [[nodiscard]] const QString& name() const { return name_; }
  [[nodiscard]] const QKeySequence& shortcut() const { return shortcut_; }
  [[nodiscard]] virtual Qt::CursorShape cursor() const { return Qt::ArrowCursor; }

  // Called when the tool becomes active on a document, and when it stops being active.
  virtual void activate(const ToolContext& context);
  virtual void deactivate();

  virtual void mouse_pressed(const ToolMouseEvent& event) = 0;
  virtual void mouse_moved(const ToolMouseEvent& event) = 0;
  virtual void mouse_released(const ToolMouseEvent& event) = 0;
  // Escape: abandons the gesture in progress. Returns false when there was none.
  virtual bool cancel() = 0;

 Q_SIGNALS:
  void statusMessage(const QString& text);

 protected:
  // Redraws the tool's handles after the document changed under it.
  virtual void refresh() {}
  // A gesture is a drag once the pointer left a few pixels around where it was pressed.
  [[nodiscard]] static bool is_drag(const QPoint& from_px, const QPoint& to_px);
  // Handle hit test in viewport pixels, so handles are as easy to grab at every zoom.
  [[nodiscard]] bool near_px(const Point2& world, const QPoint& view_px) const;
  // The same tolerance in metres at the view's zoom, for hit tests on lines (signs).
  [[nodiscard]] double tolerance_m() const;

  ToolContext context_;

 private:
  QString name_;
  QKeySequence shortcut_;
  QMetaObject::Connection selection_connection_;
  QMetaObject::Connection change_connection_;
  QMetaObject::Connection room_connection_;
};

}  // namespace floorcue::editor
