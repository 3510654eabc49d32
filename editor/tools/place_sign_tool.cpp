#include "editor/tools/place_sign_tool.hpp"

#include "core/signs/sign_snap.hpp"
#include "editor/commands/sign_commands.hpp"
#include "editor/document/map_document.hpp"
#include "editor/view/map_scene.hpp"

namespace floorcue::editor {

PlaceSignTool::PlaceSignTool(QObject* parent)
    : AbstractTool(tr("Place sign"), QKeySequence(Qt::Key_T), parent) {}

void PlaceSignTool::mouse_pressed(const ToolMouseEvent& event) {
  if (event.button != Qt::LeftButton) return;
  pressed_ = true;
  press_px_ = event.view_px;
}

void PlaceSignTool::mouse_released(const ToolMouseEvent& event) {
  if (event.button != Qt::LeftButton || !pressed_) return;
  pressed_ = false;
  if (is_drag(press_px_, event.view_px)) return;  // a click places, a drag was something else
  MapDocument* document = context_.document;
  const OccupancyGrid& grid = document->level().floor_plan.grid;
  const std::optional<SignPose> pose = grid.empty() ? std::nullopt : snap_sign_to_wall(grid, event.world);
  if (!pose) {
    emit statusMessage(tr("No wall within 0.5 m of the click: signs hang on walls"));
    return;
  }
  Sign sign;
  sign.id = document->map().next_sign_id();
  sign.room_id = context_.scene->room_at(event.world);
  sign.position = pose->position;
  sign.facing_rad = pose->facing_rad;
  document->undo_stack()->push(new AddSigns(document, document->level_index(), {sign}));
  document->set_selected_sign(sign.id);
}

bool PlaceSignTool::cancel() {
  if (!pressed_) return false;
  pressed_ = false;
  return true;
}

}  // namespace floorcue::editor
