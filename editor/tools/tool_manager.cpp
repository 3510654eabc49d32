#include "editor/tools/tool_manager.hpp"

#include "editor/tools/draw_object_tool.hpp"
#include "editor/tools/place_sign_tool.hpp"
#include "editor/tools/room_tool.hpp"
#include "editor/tools/see_from_here_tool.hpp"
#include "editor/tools/select_tool.hpp"
#include "editor/view/map_view.hpp"

namespace floorcue::editor {

ToolManager::ToolManager(QObject* parent) : QObject(parent) {
  tools_ = {new SelectTool(this), new DrawObjectTool(this), new RoomTool(this), new PlaceSignTool(this),
            new SeeFromHereTool(this)};
  for (AbstractTool* tool : tools_)
    connect(tool, &AbstractTool::statusMessage, this, &ToolManager::statusMessage);
  active_ = tools_.front();
}

void ToolManager::set_active(AbstractTool* tool) {
  if (tool == active_ || tool == nullptr) return;
  if (context_.document != nullptr) active_->deactivate();
  active_ = tool;
  if (context_.document != nullptr) {
    active_->activate(context_);
    context_.view->set_tool(active_);
  }
  emit activeToolChanged(active_);
}

void ToolManager::set_context(MapDocument* document, MapScene* scene, MapView* view) {
  if (context_.document != nullptr) active_->deactivate();
  context_ = {document, scene, view, &settings_};
  if (view != nullptr) view->set_tool(document != nullptr ? active_ : nullptr);
  if (document != nullptr) active_->activate(context_);
}

}  // namespace floorcue::editor
