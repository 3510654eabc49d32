#pragma once

#include <QGraphicsView>

#include "core/map/geometry.hpp"

namespace floorcue::editor {

class AbstractTool;
class MapScene;

// The map on screen: zoom at the cursor with the wheel, pan with the middle button or with
// Space + left drag, fit to window, a scale bar in the corner. Every other mouse gesture goes
// to the active tool.
class MapView final : public QGraphicsView {
  Q_OBJECT

 public:
  explicit MapView(QWidget* parent = nullptr);

  void set_map_scene(MapScene* scene);
  void set_tool(AbstractTool* tool);
  [[nodiscard]] AbstractTool* tool() const { return tool_; }

  // Screen pixels per metre at the current zoom.
  [[nodiscard]] double pixels_per_metre() const;
  void zoom_by(double factor);  // about the centre of the view
  void fit_to_window();
  // Scrolls so that this world rectangle is visible (zooming out if it does not fit).
  void frame(const Rect& world);

 Q_SIGNALS:
  void cursorMoved(const Point2& world);
  void cursorLeft();
  void zoomChanged(double pixels_per_metre);

 protected:
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;
  void leaveEvent(QEvent* event) override;
  void drawForeground(QPainter* painter, const QRectF& rect) override;

 private:
  void zoom_at(double factor, const QPoint& view_px);
  void update_cursor();

  MapScene* map_scene_ = nullptr;
  AbstractTool* tool_ = nullptr;
  bool space_held_ = false;
  bool panning_ = false;
  QPoint pan_last_px_;
};

}  // namespace floorcue::editor
