#pragma once

#include "core/map/geometry.hpp"
#include "editor/tools/abstract_tool.hpp"

namespace floorcue::editor {

// Edit rooms (R): click a room to select it; drag one of its vertices to reshape it (one
// ChangeRoomRegion command per drag).
class RoomTool final : public AbstractTool {
  Q_OBJECT

 public:
  explicit RoomTool(QObject* parent = nullptr);

  void mouse_pressed(const ToolMouseEvent& event) override;
  void mouse_moved(const ToolMouseEvent& event) override;
  void mouse_released(const ToolMouseEvent& event) override;
  bool cancel() override;

 protected:
  void refresh() override;

 private:
  [[nodiscard]] Polygon dragged_region(const Point2& world) const;

  int room_id_ = -1;  // the room whose vertex is being dragged, -1 = none
  int vertex_ = -1;
  Polygon start_region_;
  QPoint press_px_;
  bool dragged_ = false;
};

}  // namespace floorcue::editor
