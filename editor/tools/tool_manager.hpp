#pragma once

#include <vector>

#include <QObject>

#include "editor/tools/abstract_tool.hpp"

namespace floorcue::editor {

// Owns the tools and their settings, and keeps exactly one of them active on the current
// document's view.
class ToolManager final : public QObject {
  Q_OBJECT

 public:
  explicit ToolManager(QObject* parent = nullptr);

  [[nodiscard]] const std::vector<AbstractTool*>& tools() const { return tools_; }
  [[nodiscard]] AbstractTool* active() const { return active_; }
  void set_active(AbstractTool* tool);

  [[nodiscard]] ToolSettings& settings() { return settings_; }
  // The document, scene and view the tools work on (all null: no document open).
  void set_context(MapDocument* document, MapScene* scene, MapView* view);

 Q_SIGNALS:
  void activeToolChanged(AbstractTool* tool);
  void statusMessage(const QString& text);

 private:
  std::vector<AbstractTool*> tools_;
  AbstractTool* active_ = nullptr;
  ToolSettings settings_;
  ToolContext context_;
};

}  // namespace floorcue::editor
