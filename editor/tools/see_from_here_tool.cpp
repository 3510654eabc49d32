#include "editor/tools/see_from_here_tool.hpp"

namespace floorcue::editor {

SeeFromHereTool::SeeFromHereTool(QObject* parent)
    : AbstractTool(tr("See from here"), QKeySequence(Qt::Key_V), parent) {}

void SeeFromHereTool::mouse_pressed(const ToolMouseEvent& event) {
  if (event.button == Qt::LeftButton) emit pointPicked(event.world);
}

}  // namespace floorcue::editor
