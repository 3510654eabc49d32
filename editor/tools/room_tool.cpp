#include "editor/tools/room_tool.hpp"

#include "editor/commands/change_room_region.hpp"
#include "editor/document/map_document.hpp"
#include "editor/view/map_scene.hpp"
#include "editor/view/scene_coords.hpp"

namespace floorcue::editor {

RoomTool::RoomTool(QObject* parent) : AbstractTool(tr("Edit rooms"), QKeySequence(Qt::Key_R), parent) {}

void RoomTool::mouse_pressed(const ToolMouseEvent& event) {
  if (event.button != Qt::LeftButton || room_id_ >= 0) return;
  MapDocument* document = context_.document;
  if (const Room* room = document->level().find_room(document->selected_room())) {
    for (size_t i = 0; i < room->region.size(); ++i) {
      if (near_px(room->region[i], event.view_px)) {
        room_id_ = room->id;
        vertex_ = static_cast<int>(i);
        start_region_ = room->region;
        press_px_ = event.view_px;
        dragged_ = false;
        return;
      }
    }
  }
  document->set_selected_objects({});
  document->set_selected_room(context_.scene->room_at(event.world));
}

Polygon RoomTool::dragged_region(const Point2& world) const {
  Polygon region = start_region_;
  region[static_cast<size_t>(vertex_)] = context_.settings->snap(world);
  return region;
}

void RoomTool::mouse_moved(const ToolMouseEvent& event) {
  if (room_id_ < 0) return;
  if (!dragged_ && !is_drag(press_px_, event.view_px)) return;
  dragged_ = true;
  const Polygon region = dragged_region(event.world);
  context_.scene->preview_room_region(room_id_, region);
  std::vector<QPointF> points;
  for (const Point2& p : region) points.push_back(to_scene(p));
  context_.scene->set_handles(points);
}

void RoomTool::mouse_released(const ToolMouseEvent& event) {
  if (event.button != Qt::LeftButton || room_id_ < 0) return;
  const int room_id = room_id_;
  room_id_ = -1;
  context_.scene->end_previews();
  if (dragged_) {
    Polygon region = dragged_region(event.world);
    if (region != start_region_) {
      MapDocument* document = context_.document;
      document->undo_stack()->push(
          new ChangeRoomRegion(document, document->level_index(), room_id, start_region_, std::move(region)));
    }
  }
  refresh();
}

bool RoomTool::cancel() {
  if (room_id_ < 0 || context_.scene == nullptr) return false;
  room_id_ = -1;
  context_.scene->end_previews();
  refresh();
  return true;
}

void RoomTool::refresh() {
  if (context_.document == nullptr || room_id_ >= 0) return;
  std::vector<QPointF> points;
  if (const Room* room = context_.document->level().find_room(context_.document->selected_room())) {
    for (const Point2& p : room->region) points.push_back(to_scene(p));
  }
  context_.scene->set_handles(points);
}

}  // namespace floorcue::editor
