#pragma once

#include <optional>
#include <vector>

#include "core/map/semantic_map.hpp"
#include "editor/commands/change_object_rects.hpp"
#include "editor/tools/abstract_tool.hpp"
#include "editor/tools/resize_handles.hpp"

namespace floorcue::editor {

// Select (S): click an object to select it (Shift/Ctrl adds or removes), drag on empty space
// for a rubber band, drag a selected object to move the selection, drag a handle of a single
// selected object to resize it. A click on empty space selects the room there. A click on a
// sign selects it, and dragging it moves it along the walls (snapped as placing does).
class SelectTool final : public AbstractTool {
  Q_OBJECT

 public:
  explicit SelectTool(QObject* parent = nullptr);

  void mouse_pressed(const ToolMouseEvent& event) override;
  void mouse_moved(const ToolMouseEvent& event) override;
  void mouse_released(const ToolMouseEvent& event) override;
  bool cancel() override;

 protected:
  void refresh() override;

 private:
  enum class Mode { kIdle, kPressedEmpty, kRubberBand, kMoving, kResizing, kMovingSign };

  [[nodiscard]] std::optional<Handle> handle_at(const QPoint& view_px) const;
  [[nodiscard]] std::vector<ObjectRectChange> moved_rects(const Point2& world) const;
  [[nodiscard]] ObjectRectChange resized_rect(const Point2& world) const;
  void finish_click(const ToolMouseEvent& event);
  // The grabbed sign where a drag to `world` takes it: onto the wall nearest to it; where it
  // was when no wall is near.
  [[nodiscard]] Sign dragged_sign(const Point2& world) const;

  Mode mode_ = Mode::kIdle;
  Point2 press_world_;
  QPoint press_px_;
  QPointF press_scene_;
  bool dragged_ = false;
  bool additive_ = false;
  Handle handle_ = Handle::kTopLeft;
  std::vector<ObjectRectChange> start_rects_;  // before = after = rect at the press
  Sign start_sign_;                            // the grabbed sign at the press
};

}  // namespace floorcue::editor
