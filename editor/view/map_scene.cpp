#include "editor/view/map_scene.hpp"

#include <algorithm>

#include <QGraphicsEllipseItem>
#include <QGraphicsItemGroup>
#include <QGraphicsLineItem>
#include <QGraphicsPathItem>
#include <QGraphicsPixmapItem>
#include <QPainterPath>
#include <QPen>

#include "core/map/lidar_obstacles.hpp"
#include "core/signs/sign_reading.hpp"
#include "editor/document/map_document.hpp"
#include "editor/view/floor_plan_image.hpp"
#include "editor/view/map_items.hpp"
#include "editor/view/scene_coords.hpp"

namespace floorcue::editor {

MapScene::MapScene(MapDocument* document, QObject* parent) : QGraphicsScene(parent), document_(document) {
  const auto on_level = [this](auto fn) {
    return [this, fn](int level, int id) {
      if (level == document_->level_index()) (this->*fn)(id);
    };
  };
  connect(document_, &MapDocument::objectAdded, this, on_level(&MapScene::update_object));
  connect(document_, &MapDocument::objectChanged, this, on_level(&MapScene::update_object));
  connect(document_, &MapDocument::objectRemoved, this, on_level(&MapScene::remove_object_item));
  connect(document_, &MapDocument::roomChanged, this, on_level(&MapScene::update_room));
  connect(document_, &MapDocument::signAdded, this, on_level(&MapScene::update_sign));
  connect(document_, &MapDocument::signChanged, this, on_level(&MapScene::update_sign));
  connect(document_, &MapDocument::signRemoved, this, on_level(&MapScene::update_sign));
  connect(document_, &MapDocument::roomsReset, this, [this](int level) {
    if (level == document_->level_index()) rebuild_rooms();
  });
  connect(document_, &MapDocument::categoriesChanged, this, &MapScene::rebuild_rooms);
  connect(document_, &MapDocument::levelChanged, this, &MapScene::rebuild);
  connect(document_, &MapDocument::classChanged, this, [this](const std::string& class_name) {
    for (const Object& o : document_->level().objects) {
      if (o.class_name == class_name) update_object(o.id);
    }
  });
  connect(document_, &MapDocument::selectionChanged, this, &MapScene::update_selection);
  rebuild();
}

MapScene::~MapScene() = default;

QRectF MapScene::map_rect() const {
  if (floor_plan_ != nullptr) return floor_plan_->sceneBoundingRect();
  QRectF r;
  for (const auto& [id, item] : rooms_) r |= item->sceneBoundingRect();
  for (const auto& [id, item] : objects_) r |= item->sceneBoundingRect();
  return r.isEmpty() ? QRectF(-1, -1, 2, 2) : r;
}

void MapScene::rebuild() {
  clear();  // deletes every item
  objects_.clear();
  rooms_.clear();
  labels_.clear();
  signs_.clear();
  handles_.clear();
  floor_plan_ = nullptr;
  visibility_ = nullptr;
  readable_ = nullptr;
  readable_sign_.reset();
  rays_ = nullptr;
  preview_ = nullptr;
  preview_particles_ = 0;
  const OccupancyGrid& grid = document_->level().floor_plan.grid;
  if (!grid.empty()) {
    floor_plan_ = addPixmap(QPixmap::fromImage(floor_plan_image(grid)));
    floor_plan_->setTransformationMode(Qt::FastTransformation);  // crisp cells when zoomed in
    floor_plan_->setTransform(QTransform::fromScale(grid.resolution_m_per_px(), grid.resolution_m_per_px()));
    floor_plan_->setPos(to_scene(grid.corner(0, 0)));
    floor_plan_->setZValue(z::kFloorPlan);
  }
  draft_ = addRect(QRectF());
  draft_->setZValue(z::kOverlay);
  draft_->setVisible(false);
  rebuild_rooms();
  for (const Object& o : document_->level().objects) update_object(o.id);
  for (const Sign& s : document_->level().signs) update_sign(s.id);
  const QRectF r = map_rect();
  const double margin = 0.25 * std::max(r.width(), r.height());
  setSceneRect(r.adjusted(-margin, -margin, margin, margin));
  update_selection();
}

void MapScene::rebuild_rooms() {
  for (const auto& [id, item] : rooms_) delete item;
  for (const auto& [id, label] : labels_) delete label;
  rooms_.clear();
  labels_.clear();
  for (const Room& r : document_->level().rooms) update_room(r.id);
  update_selection();
}

void MapScene::update_object(int id) {
  const Object* object = document_->level().find_object(id);
  if (object == nullptr) return remove_object_item(id);
  ObjectItem*& item = objects_[id];
  if (item == nullptr) {
    item = new ObjectItem(id);
    addItem(item);
  }
  item->update_from(*object, class_color(document_->map(), object->class_name),
                    is_lidar_obstacle(document_->map(), *object));
  item->setVisible(class_visible(object->class_name));
  item->set_highlighted(document_->selected_objects().contains(id));
}

void MapScene::remove_object_item(int id) {
  const auto it = objects_.find(id);
  if (it == objects_.end()) return;
  delete it->second;
  objects_.erase(it);
}

void MapScene::update_sign(int id) {
  const Sign* sign = document_->level().find_sign(id);
  if (sign == nullptr) {
    if (const auto it = signs_.find(id); it != signs_.end()) {
      delete it->second;
      signs_.erase(it);
    }
    return;
  }
  SignItem*& item = signs_[id];
  if (item == nullptr) {
    item = new SignItem(id);
    addItem(item);
  }
  item->update_from(*sign);
  item->set_highlighted(document_->selected_sign() == id);
  if (id == document_->selected_sign()) update_readable();
}

void MapScene::update_readable() {
  const Sign* sign = document_->level().find_sign(document_->selected_sign());
  const OccupancyGrid& grid = document_->level().floor_plan.grid;
  if (sign != nullptr && readable_sign_ == *sign) return;
  delete readable_;
  readable_ = nullptr;
  readable_sign_.reset();
  if (sign == nullptr || grid.empty()) return;
  // One sign's cells within its reading range: milliseconds, so no worker thread as for the
  // visibility maps.
  const QImage image =
      readable_cells_image(grid, readable_cells(grid, *sign, SignReadingConfig{}), sign_color());
  readable_ = addPixmap(QPixmap::fromImage(image));
  readable_->setTransformationMode(Qt::FastTransformation);
  readable_->setTransform(QTransform::fromScale(grid.resolution_m_per_px(), grid.resolution_m_per_px()));
  readable_->setPos(to_scene(grid.corner(0, 0)));
  readable_->setZValue(z::kRooms + 0.6);  // as the visibility heat map: under the objects
  readable_sign_ = *sign;
}

QImage MapScene::readable_overlay() const {
  return readable_ == nullptr ? QImage() : readable_->pixmap().toImage();
}

void MapScene::update_room(int id) {
  const Room* room = document_->level().find_room(id);
  RoomItem*& item = rooms_[id];
  RoomLabel*& label = labels_[id];
  if (room == nullptr) {
    delete item;
    delete label;
    rooms_.erase(id);
    labels_.erase(id);
    return;
  }
  if (item == nullptr) {
    item = new RoomItem(id);
    addItem(item);
    label = new RoomLabel();
    addItem(label);
  }
  item->update_from(*room, category_tint(document_->map(), room->category));
  label->update_from(*room);
  item->set_highlighted(document_->selected_room() == id);
}

void MapScene::update_selection() {
  for (const auto& [id, item] : objects_) item->set_highlighted(document_->selected_objects().contains(id));
  for (const auto& [id, item] : rooms_) item->set_highlighted(document_->selected_room() == id);
  for (const auto& [id, item] : signs_) item->set_highlighted(document_->selected_sign() == id);
  update_readable();
}

int MapScene::sign_at(const QPointF& scene_pos, double tolerance_m) const {
  for (const auto& [id, item] : signs_) {
    if (item->hit(scene_pos, tolerance_m)) return id;
  }
  return -1;
}

int MapScene::object_at(const QPointF& scene_pos) const {
  const ObjectItem* best = nullptr;
  for (const auto& [id, item] : objects_) {
    if (!item->isVisible() || !item->rect().contains(scene_pos)) continue;
    if (best == nullptr || item->zValue() > best->zValue()) best = item;
  }
  return best == nullptr ? -1 : best->id();
}

std::set<int> MapScene::objects_in(const QRectF& scene_rect) const {
  std::set<int> ids;
  const QRectF r = scene_rect.normalized();
  for (const auto& [id, item] : objects_) {
    if (item->isVisible() && r.intersects(item->rect())) ids.insert(id);
  }
  return ids;
}

int MapScene::room_at(const Point2& world) const {
  const Level& level = document_->level();
  int best = -1;
  double best_area = 0;
  for (int id : level.rooms_at(world)) {
    const double area = std::abs(signed_area(level.find_room(id)->region));
    if (best < 0 || area < best_area) {
      best = id;
      best_area = area;
    }
  }
  return best;
}

void MapScene::set_class_visible(const std::string& class_name, bool visible) {
  if (visible == class_visible(class_name)) return;
  if (visible) {
    hidden_classes_.erase(class_name);
  } else {
    hidden_classes_.insert(class_name);
  }
  for (const Object& o : document_->level().objects) {
    if (o.class_name == class_name) update_object(o.id);
  }
  emit classVisibilityChanged();
}

bool MapScene::class_visible(const std::string& class_name) const {
  return !hidden_classes_.contains(class_name);
}

void MapScene::preview_object_rect(int id, const Rect& rect) {
  if (const auto it = objects_.find(id); it != objects_.end()) it->second->setRect(to_scene(rect));
}

void MapScene::preview_room_region(int id, const Polygon& region) {
  const auto it = rooms_.find(id);
  if (it == rooms_.end()) return;
  QPolygonF polygon;
  for (const Point2& p : region) polygon << to_scene(p);
  it->second->setPolygon(polygon);
}

void MapScene::preview_sign(const Sign& sign) {
  if (const auto it = signs_.find(sign.id); it != signs_.end()) it->second->update_from(sign);
}

void MapScene::end_previews() {
  for (const Object& o : document_->level().objects) update_object(o.id);
  for (const Sign& s : document_->level().signs) update_sign(s.id);
  for (const Room& r : document_->level().rooms) update_room(r.id);
  set_draft_rect({}, {});
  set_handles({});
}

void MapScene::set_draft_rect(const QRectF& scene_rect, const QColor& color) {
  draft_->setVisible(!scene_rect.isNull());
  if (scene_rect.isNull()) return;
  QPen pen(color.isValid() ? color.darker(150) : QColor(20, 110, 255), 1.5, Qt::DashLine);
  pen.setCosmetic(true);
  draft_->setPen(pen);
  QColor fill = color.isValid() ? color : QColor(20, 110, 255);
  fill.setAlpha(60);
  draft_->setBrush(fill);
  draft_->setRect(scene_rect.normalized());
}

void MapScene::set_visibility_overlay(const QImage& image) {
  delete visibility_;
  visibility_ = nullptr;
  const OccupancyGrid& grid = document_->level().floor_plan.grid;
  if (image.isNull() || grid.empty()) return;
  visibility_ = addPixmap(QPixmap::fromImage(image));
  visibility_->setTransformationMode(Qt::FastTransformation);
  visibility_->setTransform(QTransform::fromScale(grid.resolution_m_per_px(), grid.resolution_m_per_px()));
  visibility_->setPos(to_scene(grid.corner(0, 0)));
  visibility_->setZValue(z::kRooms + 0.5);  // over the room tints, under the objects
}

QImage MapScene::visibility_overlay() const {
  return visibility_ == nullptr ? QImage() : visibility_->pixmap().toImage();
}

void MapScene::set_rays(const std::vector<SceneRay>& rays) {
  delete rays_;
  rays_ = nullptr;
  if (rays.empty()) return;
  rays_ = new QGraphicsItemGroup;
  for (const SceneRay& r : rays) {
    QPen pen(r.color, 1.5);
    pen.setCosmetic(true);
    auto* line = new QGraphicsLineItem(r.line);
    line->setPen(pen);
    rays_->addToGroup(line);
  }
  rays_->setZValue(z::kLabels + 0.5);
  addItem(rays_);
}

int MapScene::ray_count() const {
  return rays_ == nullptr ? 0 : static_cast<int>(rays_->childItems().size());
}

void MapScene::set_preview(const QVector<QPointF>& particles_world, const QPolygonF& estimate_world,
                           const QPolygonF& truth_world) {
  delete preview_;
  preview_ = nullptr;
  preview_particles_ = static_cast<int>(particles_world.size());
  if (particles_world.isEmpty() && estimate_world.isEmpty() && truth_world.isEmpty()) return;
  preview_ = new QGraphicsItemGroup;
  const auto path = [this](const QPolygonF& world, const QColor& color) {
    QPainterPath p;
    for (int i = 0; i < world.size(); ++i) {
      const QPointF s = to_scene(Point2(world[i].x(), world[i].y()));
      if (i == 0) {
        p.moveTo(s);
      } else {
        p.lineTo(s);
      }
    }
    QPen pen(color, 2.0);
    pen.setCosmetic(true);
    auto* item = new QGraphicsPathItem(p);
    item->setPen(pen);
    preview_->addToGroup(item);
  };
  path(truth_world, QColor(30, 160, 40));     // ground truth: green
  path(estimate_world, QColor(220, 40, 40));  // estimate: red
  const double r = 0.04;
  for (const QPointF& w : particles_world) {
    auto* dot = new QGraphicsEllipseItem(
        QRectF(to_scene(Point2(w.x(), w.y())) - QPointF(r, r), QSizeF(2 * r, 2 * r)));
    dot->setPen(Qt::NoPen);
    dot->setBrush(QColor(40, 90, 230, 160));
    preview_->addToGroup(dot);
  }
  preview_->setZValue(z::kLabels + 0.6);
  addItem(preview_);
}

void MapScene::set_handles(const std::vector<QPointF>& scene_points) {
  while (handles_.size() > scene_points.size()) {
    delete handles_.back();
    handles_.pop_back();
  }
  while (handles_.size() < scene_points.size()) {
    handles_.push_back(new HandleItem());
    addItem(handles_.back());
  }
  for (size_t i = 0; i < scene_points.size(); ++i) handles_[i]->setPos(scene_points[i]);
}

}  // namespace floorcue::editor
