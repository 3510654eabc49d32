#include "editor/tools/draw_object_tool.hpp"

#include "editor/commands/add_remove_objects.hpp"
#include "editor/document/map_document.hpp"
#include "editor/view/map_items.hpp"
#include "editor/view/map_scene.hpp"
#include "editor/view/scene_coords.hpp"

namespace floorcue::editor {

DrawObjectTool::DrawObjectTool(QObject* parent)
    : AbstractTool(tr("Draw object"), QKeySequence(Qt::Key_O), parent) {}

Rect DrawObjectTool::drawn_rect(const Point2& world) const {
  const Point2 end = context_.settings->snap(world);
  return Rect{start_.x(), start_.y(), end.x(), end.y()}.normalized();
}

void DrawObjectTool::mouse_pressed(const ToolMouseEvent& event) {
  if (event.button != Qt::LeftButton || drawing_) return;
  if (context_.document->map().find_class(context_.settings->current_class) == nullptr) {
    emit statusMessage(tr("Choose the class of the new object in the class palette first"));
    return;
  }
  drawing_ = true;
  start_ = context_.settings->snap(event.world);
  press_px_ = event.view_px;
}

void DrawObjectTool::mouse_moved(const ToolMouseEvent& event) {
  if (!drawing_) return;
  const QColor color = class_color(context_.document->map(), context_.settings->current_class);
  context_.scene->set_draft_rect(to_scene(drawn_rect(event.world)), color);
}

void DrawObjectTool::mouse_released(const ToolMouseEvent& event) {
  if (event.button != Qt::LeftButton || !drawing_) return;
  drawing_ = false;
  context_.scene->set_draft_rect({}, {});
  const Rect rect = drawn_rect(event.world);
  if (!is_drag(press_px_, event.view_px) || !rect.valid()) return;  // a click draws nothing
  MapDocument* document = context_.document;
  Object object;
  object.id = document->map().next_object_id();
  object.class_name = context_.settings->current_class;
  object.rect = rect;
  document->undo_stack()->push(new AddObjects(document, document->level_index(), {object}));
  document->set_selected_objects({object.id});
}

bool DrawObjectTool::cancel() {
  if (!drawing_) return false;
  drawing_ = false;
  context_.scene->set_draft_rect({}, {});
  return true;
}

}  // namespace floorcue::editor
