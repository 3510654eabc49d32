#include "editor/view/map_view.hpp"

#include <algorithm>
#include <cmath>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QScrollBar>
#include <QWheelEvent>

#include "editor/tools/abstract_tool.hpp"
#include "editor/view/map_scene.hpp"
#include "editor/view/scale_bar.hpp"
#include "editor/view/scene_coords.hpp"

namespace floorcue::editor {

namespace {
constexpr double kWheelStep = 1.2;  // zoom factor per wheel notch
constexpr double kMinPixelsPerMetre = 0.5;
constexpr double kMaxPixelsPerMetre = 2000;
}  // namespace

MapView::MapView(QWidget* parent) : QGraphicsView(parent) {
  setRenderHints(QPainter::Antialiasing);
  setDragMode(QGraphicsView::NoDrag);
  setTransformationAnchor(QGraphicsView::NoAnchor);
  setResizeAnchor(QGraphicsView::AnchorViewCenter);
  setViewportUpdateMode(QGraphicsView::FullViewportUpdate);  // the scale bar is drawn on top
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setBackgroundBrush(QColor(236, 236, 236));
  // Panning is done with the middle button or Space + drag; scroll bars would only take room.
  setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
}

void MapView::set_map_scene(MapScene* scene) {
  map_scene_ = scene;
  setScene(scene);
  fit_to_window();
}

void MapView::set_tool(AbstractTool* tool) {
  tool_ = tool;
  update_cursor();
}

double MapView::pixels_per_metre() const { return transform().m11(); }

void MapView::zoom_at(double factor, const QPoint& view_px) {
  const double target = std::clamp(pixels_per_metre() * factor, kMinPixelsPerMetre, kMaxPixelsPerMetre);
  factor = target / pixels_per_metre();
  // Keep the scene point under the cursor where it is.
  const QPointF before = mapToScene(view_px);
  scale(factor, factor);
  const QPointF after = mapToScene(view_px);
  const QPointF shift = (after - before) * pixels_per_metre();
  horizontalScrollBar()->setValue(horizontalScrollBar()->value() - static_cast<int>(std::lround(shift.x())));
  verticalScrollBar()->setValue(verticalScrollBar()->value() - static_cast<int>(std::lround(shift.y())));
  emit zoomChanged(pixels_per_metre());
}

void MapView::zoom_by(double factor) { zoom_at(factor, viewport()->rect().center()); }

void MapView::fit_to_window() {
  if (map_scene_ == nullptr) return;
  const QRectF r = map_scene_->map_rect();
  fitInView(r.adjusted(-0.02 * r.width(), -0.02 * r.height(), 0.02 * r.width(), 0.02 * r.height()),
            Qt::KeepAspectRatio);
  emit zoomChanged(pixels_per_metre());
}

void MapView::frame(const Rect& world) {
  const QRectF r = to_scene(world);
  const QRectF visible = mapToScene(viewport()->rect()).boundingRect();
  if (r.width() > visible.width() || r.height() > visible.height()) {
    fitInView(r.adjusted(-r.width(), -r.height(), r.width(), r.height()), Qt::KeepAspectRatio);
    emit zoomChanged(pixels_per_metre());
  }
  centerOn(r.center());
}

void MapView::wheelEvent(QWheelEvent* event) {
  const double notches = event->angleDelta().y() / 120.0;
  if (notches == 0) return;
  zoom_at(std::pow(kWheelStep, notches), event->position().toPoint());
  event->accept();
}

void MapView::mousePressEvent(QMouseEvent* event) {
  setFocus();
  if (event->button() == Qt::MiddleButton || (event->button() == Qt::LeftButton && space_held_)) {
    panning_ = true;
    pan_last_px_ = event->position().toPoint();
    viewport()->setCursor(Qt::ClosedHandCursor);
    return;
  }
  if (tool_ == nullptr || map_scene_ == nullptr) return;
  const QPointF scene_pos = mapToScene(event->position().toPoint());
  tool_->mouse_pressed(
      {to_world(scene_pos), scene_pos, event->position().toPoint(), event->button(), event->modifiers()});
}

void MapView::mouseMoveEvent(QMouseEvent* event) {
  const QPoint px = event->position().toPoint();
  const QPointF scene_pos = mapToScene(px);
  emit cursorMoved(to_world(scene_pos));
  if (panning_) {
    const QPoint delta = px - pan_last_px_;
    pan_last_px_ = px;
    horizontalScrollBar()->setValue(horizontalScrollBar()->value() - delta.x());
    verticalScrollBar()->setValue(verticalScrollBar()->value() - delta.y());
    return;
  }
  if (tool_ != nullptr && map_scene_ != nullptr) {
    tool_->mouse_moved({to_world(scene_pos), scene_pos, px, Qt::NoButton, event->modifiers()});
  }
}

void MapView::mouseReleaseEvent(QMouseEvent* event) {
  if (panning_ && (event->button() == Qt::MiddleButton || event->button() == Qt::LeftButton)) {
    panning_ = false;
    update_cursor();
    return;
  }
  if (tool_ == nullptr || map_scene_ == nullptr) return;
  const QPointF scene_pos = mapToScene(event->position().toPoint());
  tool_->mouse_released(
      {to_world(scene_pos), scene_pos, event->position().toPoint(), event->button(), event->modifiers()});
}

void MapView::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
    space_held_ = true;
    viewport()->setCursor(Qt::OpenHandCursor);
    return;
  }
  QGraphicsView::keyPressEvent(event);
}

void MapView::keyReleaseEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
    space_held_ = false;
    update_cursor();
    return;
  }
  QGraphicsView::keyReleaseEvent(event);
}

void MapView::leaveEvent(QEvent* event) {
  emit cursorLeft();
  QGraphicsView::leaveEvent(event);
}

void MapView::update_cursor() {
  viewport()->setCursor(space_held_        ? Qt::OpenHandCursor
                        : tool_ != nullptr ? tool_->cursor()
                                           : Qt::ArrowCursor);
}

void MapView::drawForeground(QPainter* painter, const QRectF& /*rect*/) {
  if (map_scene_ == nullptr) return;
  painter->save();
  painter->resetTransform();
  draw_scale_bar(*painter, viewport()->rect(), pixels_per_metre());
  painter->restore();
}

}  // namespace floorcue::editor
