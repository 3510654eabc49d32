#pragma once

#include "editor/tools/abstract_tool.hpp"

namespace floorcue::editor {

// Draw object (O): drag a rectangle; on release it becomes an object of the class chosen in
// the palette (one AddObjects command) and is selected.
class DrawObjectTool final : public AbstractTool {
  Q_OBJECT

 public:
  explicit DrawObjectTool(QObject* parent = nullptr);
  [[nodiscard]] Qt::CursorShape cursor() const override { return Qt::CrossCursor; }

  void mouse_pressed(const ToolMouseEvent& event) override;
  void mouse_moved(const ToolMouseEvent& event) override;
  void mouse_released(const ToolMouseEvent& event) override;
  bool cancel() override;

 private:
  [[nodiscard]] Rect drawn_rect(const Point2& world) const;

  bool drawing_ = false;
  Point2 start_;
  QPoint press_px_;
};

}  // namespace floorcue::editor
