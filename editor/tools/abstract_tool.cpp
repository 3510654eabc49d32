#include "editor/tools/abstract_tool.hpp"

#include <cmath>
#include <utility>

#include "editor/document/map_document.hpp"
#include "editor/view/map_scene.hpp"
#include "editor/view/map_view.hpp"
#include "editor/view/scene_coords.hpp"

namespace floorcue::editor {

namespace {
constexpr int kDragThresholdPx = 3;
constexpr double kHandleTolerancePx = 7;
}  // namespace

Point2 ToolSettings::snap(const Point2& p) const { return {snap(p.x()), snap(p.y())}; }

double ToolSettings::snap(double v) const {
  if (!snap_to_grid || grid_m <= 0) return v;
  const double steps = std::round(v / grid_m);
  // Divide by the inverse when it is whole (0.1 m -> 10): 38 / 10 is the double nearest 3.8,
  // 38 * 0.1 is not, and the user typed 0.1 meaning decimals.
  const double inverse = std::round(1 / grid_m);
  return std::abs(inverse * grid_m - 1) < 1e-12 ? steps / inverse : steps * grid_m;
}

AbstractTool::AbstractTool(QString name, QKeySequence shortcut, QObject* parent)
    : QObject(parent), name_(std::move(name)), shortcut_(std::move(shortcut)) {}

void AbstractTool::activate(const ToolContext& context) {
  context_ = context;
  selection_connection_ =
      connect(context_.document, &MapDocument::selectionChanged, this, &AbstractTool::refresh);
  change_connection_ = connect(context_.document, &MapDocument::objectChanged, this, &AbstractTool::refresh);
  room_connection_ = connect(context_.document, &MapDocument::roomChanged, this, &AbstractTool::refresh);
  refresh();
}

void AbstractTool::deactivate() {
  cancel();
  if (context_.scene != nullptr) context_.scene->set_handles({});
  disconnect(selection_connection_);
  disconnect(change_connection_);
  disconnect(room_connection_);
  context_ = {};
}

bool AbstractTool::is_drag(const QPoint& from_px, const QPoint& to_px) {
  return (to_px - from_px).manhattanLength() > kDragThresholdPx;
}

bool AbstractTool::near_px(const Point2& world, const QPoint& view_px) const {
  const QPointF at = context_.view->mapFromScene(to_scene(world));
  return std::hypot(at.x() - view_px.x(), at.y() - view_px.y()) <= kHandleTolerancePx;
}

double AbstractTool::tolerance_m() const {
  const QPointF a = context_.view->mapToScene(QPoint(0, 0));
  const QPointF b = context_.view->mapToScene(QPoint(100, 0));
  return kHandleTolerancePx * std::hypot(b.x() - a.x(), b.y() - a.y()) / 100.0;
}

}  // namespace floorcue::editor
