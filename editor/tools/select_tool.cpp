#include "editor/tools/select_tool.hpp"

#include "core/signs/sign_snap.hpp"
#include "editor/commands/sign_commands.hpp"
#include "editor/document/map_document.hpp"
#include "editor/view/map_scene.hpp"
#include "editor/view/scene_coords.hpp"

namespace floorcue::editor {

SelectTool::SelectTool(QObject* parent) : AbstractTool(tr("Select"), QKeySequence(Qt::Key_S), parent) {}

std::optional<Handle> SelectTool::handle_at(const QPoint& view_px) const {
  const std::set<int>& selected = context_.document->selected_objects();
  if (selected.size() != 1) return std::nullopt;
  const Object* object = context_.document->level().find_object(*selected.begin());
  if (object == nullptr) return std::nullopt;
  const auto points = handle_points(object->rect);
  for (int i = 0; i < kHandleCount; ++i) {
    if (near_px(points[static_cast<size_t>(i)], view_px)) return static_cast<Handle>(i);
  }
  return std::nullopt;
}

void SelectTool::mouse_pressed(const ToolMouseEvent& event) {
  if (event.button != Qt::LeftButton || mode_ != Mode::kIdle) return;
  MapDocument* document = context_.document;
  press_world_ = event.world;
  press_px_ = event.view_px;
  press_scene_ = event.scene;
  dragged_ = false;
  additive_ = (event.modifiers & (Qt::ShiftModifier | Qt::ControlModifier)) != 0;
  start_rects_.clear();
  if (const auto handle = handle_at(event.view_px); handle && !additive_) {
    mode_ = Mode::kResizing;
    handle_ = *handle;
    const Object* object = document->level().find_object(*document->selected_objects().begin());
    start_rects_.push_back({object->id, object->rect, object->rect});
    return;
  }
  // Signs hang over the objects by their walls, so they are hit first.
  if (const int sign = context_.scene->sign_at(event.scene, tolerance_m()); sign >= 0 && !additive_) {
    document->set_selected_sign(sign);
    start_sign_ = *document->level().find_sign(sign);
    mode_ = Mode::kMovingSign;
    return;
  }
  const int hit = context_.scene->object_at(event.scene);
  if (hit < 0) {
    mode_ = Mode::kPressedEmpty;
    return;
  }
  std::set<int> selection = document->selected_objects();
  if (additive_) {
    if (!selection.erase(hit)) selection.insert(hit);
    document->set_selected_objects(selection);
    mode_ = Mode::kIdle;
    return;
  }
  if (!selection.contains(hit)) document->set_selected_objects({hit});
  mode_ = Mode::kMoving;
  const Object* grabbed = document->level().find_object(hit);
  start_rects_.push_back({hit, grabbed->rect, grabbed->rect});  // first: the one that snaps
  for (int id : document->selected_objects()) {
    const Object* o = document->level().find_object(id);
    if (id != hit) start_rects_.push_back({id, o->rect, o->rect});
  }
}

std::vector<ObjectRectChange> SelectTool::moved_rects(const Point2& world) const {
  // The object under the press snaps its lower-left corner to the grid; the others follow.
  Point2 delta = world - press_world_;
  if (!start_rects_.empty()) {
    const Rect anchor = start_rects_.front().before.normalized();
    const Point2 corner(anchor.x_min_m, anchor.y_min_m);
    delta = context_.settings->snap(corner + delta) - corner;
  }
  std::vector<ObjectRectChange> changes = start_rects_;
  for (ObjectRectChange& c : changes) {
    c.after = {c.before.x_min_m + delta.x(), c.before.y_min_m + delta.y(), c.before.x_max_m + delta.x(),
               c.before.y_max_m + delta.y()};
  }
  return changes;
}

Sign SelectTool::dragged_sign(const Point2& world) const {
  Sign sign = start_sign_;
  const OccupancyGrid& grid = context_.document->level().floor_plan.grid;
  // The grab point moves with the pointer; the sign follows it onto the nearest wall.
  const Point2 to = start_sign_.position + (world - press_world_);
  if (const std::optional<SignPose> pose = grid.empty() ? std::nullopt : snap_sign_to_wall(grid, to)) {
    sign.position = pose->position;
    sign.facing_rad = pose->facing_rad;
  }
  return sign;
}

ObjectRectChange SelectTool::resized_rect(const Point2& world) const {
  ObjectRectChange c = start_rects_.front();
  c.after = resize_rect(c.before, handle_, context_.settings->snap(world));
  return c;
}

void SelectTool::mouse_moved(const ToolMouseEvent& event) {
  if (mode_ == Mode::kIdle) return;
  if (!dragged_ && !is_drag(press_px_, event.view_px)) return;
  dragged_ = true;
  switch (mode_) {
    case Mode::kPressedEmpty:
      mode_ = Mode::kRubberBand;
      [[fallthrough]];
    case Mode::kRubberBand:
      context_.scene->set_draft_rect(QRectF(press_scene_, event.scene), {});
      break;
    case Mode::kMoving:
      for (const ObjectRectChange& c : moved_rects(event.world))
        context_.scene->preview_object_rect(c.id, c.after);
      context_.scene->set_handles({});
      break;
    case Mode::kResizing: {
      const ObjectRectChange c = resized_rect(event.world);
      context_.scene->preview_object_rect(c.id, c.after);
      std::vector<QPointF> points;
      for (const Point2& p : handle_points(c.after)) points.push_back(to_scene(p));
      context_.scene->set_handles(points);
      break;
    }
    case Mode::kMovingSign:
      context_.scene->preview_sign(dragged_sign(event.world));
      break;
    case Mode::kIdle:
      break;
  }
}

void SelectTool::mouse_released(const ToolMouseEvent& event) {
  if (event.button != Qt::LeftButton || mode_ == Mode::kIdle) return;
  MapDocument* document = context_.document;
  const Mode mode = mode_;
  mode_ = Mode::kIdle;
  context_.scene->end_previews();
  if (mode == Mode::kMoving && dragged_) {
    std::vector<ObjectRectChange> changes = moved_rects(event.world);
    if (changes.front().after != changes.front().before) {
      document->undo_stack()->push(new ChangeObjectRects(document, document->level_index(),
                                                         std::move(changes), ChangeObjectRects::Kind::kMove));
    }
  } else if (mode == Mode::kResizing && dragged_) {
    const ObjectRectChange change = resized_rect(event.world);
    if (change.after != change.before && change.after.valid()) {
      document->undo_stack()->push(new ChangeObjectRects(document, document->level_index(), {change},
                                                         ChangeObjectRects::Kind::kResize));
    }
  } else if (mode == Mode::kMovingSign && dragged_) {
    const Sign moved = dragged_sign(event.world);
    if (moved != start_sign_) {
      document->undo_stack()->push(
          new MoveSign(document, document->level_index(), moved.id, moved.position, moved.facing_rad));
    }
  } else if (mode == Mode::kRubberBand) {
    std::set<int> ids = context_.scene->objects_in(QRectF(press_scene_, event.scene));
    if (additive_) ids.merge(std::set<int>(document->selected_objects()));
    document->set_selected_objects(ids);
  } else if (mode == Mode::kPressedEmpty) {
    finish_click(event);
  }
  refresh();
}

void SelectTool::finish_click(const ToolMouseEvent& event) {
  MapDocument* document = context_.document;
  if (!additive_) document->set_selected_objects({});
  document->set_selected_room(context_.scene->room_at(event.world));
}

bool SelectTool::cancel() {
  if (mode_ == Mode::kIdle || context_.scene == nullptr) return false;
  mode_ = Mode::kIdle;
  context_.scene->end_previews();
  refresh();
  return true;
}

void SelectTool::refresh() {
  if (context_.document == nullptr || mode_ != Mode::kIdle) return;
  std::vector<QPointF> points;
  const std::set<int>& selected = context_.document->selected_objects();
  if (selected.size() == 1) {
    if (const Object* o = context_.document->level().find_object(*selected.begin())) {
      for (const Point2& p : handle_points(o->rect)) points.push_back(to_scene(p));
    }
  }
  context_.scene->set_handles(points);
}

}  // namespace floorcue::editor
