#pragma once

#include <QPoint>

#include "editor/tools/abstract_tool.hpp"

namespace floorcue::editor {

// Place sign (T): click near a wall; the sign goes onto the nearest wall face within 0.5 m
// (core/signs/sign_snap), facing the click, naming the room clicked in (one AddSigns command),
// and is selected.
class PlaceSignTool final : public AbstractTool {
  Q_OBJECT

 public:
  explicit PlaceSignTool(QObject* parent = nullptr);
  [[nodiscard]] Qt::CursorShape cursor() const override { return Qt::CrossCursor; }

  void mouse_pressed(const ToolMouseEvent& event) override;
  void mouse_moved(const ToolMouseEvent&) override {}
  void mouse_released(const ToolMouseEvent& event) override;
  bool cancel() override;

 private:
  bool pressed_ = false;
  QPoint press_px_;
};

}  // namespace floorcue::editor
