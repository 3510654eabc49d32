#pragma once

#include "editor/tools/abstract_tool.hpp"

namespace floorcue::editor {

// See from here (V): a click picks the point whose visible bearings and objects the
// Visibility dock shows. It never changes the map.
class SeeFromHereTool final : public AbstractTool {
  Q_OBJECT

 public:
  explicit SeeFromHereTool(QObject* parent = nullptr);
  [[nodiscard]] Qt::CursorShape cursor() const override { return Qt::CrossCursor; }

  void mouse_pressed(const ToolMouseEvent& event) override;
  void mouse_moved(const ToolMouseEvent&) override {}
  void mouse_released(const ToolMouseEvent&) override {}
  bool cancel() override { return false; }

 Q_SIGNALS:
  void pointPicked(const floorcue::Point2& world);
};

}  // namespace floorcue::editor
