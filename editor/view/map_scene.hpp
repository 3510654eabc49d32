#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <QGraphicsScene>
#include <QPolygonF>
#include <QVector>

#include "core/map/semantic_map.hpp"
#include "editor/view/visibility_overlay.hpp"

class QGraphicsItemGroup;
class QGraphicsPixmapItem;
class QGraphicsRectItem;

namespace floorcue::editor {

class MapDocument;
class ObjectItem;
class RoomItem;
class RoomLabel;
class HandleItem;
class SignItem;

// The graphics of the current level (scene units: metres, y flipped; see scene_coords.hpp).
// It mirrors the document: every item is rebuilt from the model when the document says an
// element changed. Tools may show previews (a dragged rectangle, handles, a rubber band) but
// never change the model through the scene.
class MapScene final : public QGraphicsScene {
  Q_OBJECT

 public:
  explicit MapScene(MapDocument* document, QObject* parent = nullptr);
  ~MapScene() override;

  [[nodiscard]] MapDocument* document() const { return document_; }
  // World rectangle of the floor plan (the part worth fitting into the window).
  [[nodiscard]] QRectF map_rect() const;

  // Hit tests on what is visible. object_at: the topmost object under the point, -1 if none.
  [[nodiscard]] int object_at(const QPointF& scene_pos) const;
  [[nodiscard]] std::set<int> objects_in(const QRectF& scene_rect) const;
  // The sign whose plaque or arrow passes within `tolerance_m` of the point, -1 if none.
  [[nodiscard]] int sign_at(const QPointF& scene_pos, double tolerance_m) const;
  // The smallest room whose region contains the point, -1 if none.
  [[nodiscard]] int room_at(const Point2& world) const;

  // Show/hide objects of a class (view state, not saved with the map).
  void set_class_visible(const std::string& class_name, bool visible);
  [[nodiscard]] bool class_visible(const std::string& class_name) const;

  // Previews shown while a tool drags; end_previews() restores what the model says.
  void preview_object_rect(int id, const Rect& rect);
  void preview_room_region(int id, const Polygon& region);
  void preview_sign(const Sign& sign);
  void end_previews();
  // A dashed rectangle (drawing, rubber band); an empty rect hides it.
  void set_draft_rect(const QRectF& scene_rect, const QColor& color);
  // Handles at these scene points (empty: none).
  void set_handles(const std::vector<QPointF>& scene_points);
  // The visibility heat map over the floor plan, one image pixel per grid cell (a null image
  // hides it), and the rays of "see from here" (empty: none). Both go when the level changes.
  void set_visibility_overlay(const QImage& image);
  [[nodiscard]] QImage visibility_overlay() const;  // null when hidden
  // Where the selected sign can be read from (core/signs/sign_reading), shown while a sign is
  // selected; null when none is.
  [[nodiscard]] QImage readable_overlay() const;
  void set_rays(const std::vector<SceneRay>& rays);
  [[nodiscard]] int ray_count() const;
  // The localization preview: a particle sample, the estimated and the true path (world
  // metres; empty: nothing).
  void set_preview(const QVector<QPointF>& particles_world, const QPolygonF& estimate_world,
                   const QPolygonF& truth_world);
  [[nodiscard]] int preview_particle_count() const { return preview_particles_; }

 Q_SIGNALS:
  void classVisibilityChanged();

 private:
  void rebuild();
  void rebuild_rooms();
  void update_object(int id);
  void update_room(int id);
  void remove_object_item(int id);
  void update_sign(int id);
  void update_selection();
  void update_readable();

  MapDocument* document_;
  QGraphicsPixmapItem* floor_plan_ = nullptr;
  QGraphicsRectItem* draft_ = nullptr;
  QGraphicsPixmapItem* visibility_ = nullptr;
  QGraphicsPixmapItem* readable_ = nullptr;
  std::optional<Sign> readable_sign_;  // the sign as readable_ shows it
  QGraphicsItemGroup* rays_ = nullptr;
  QGraphicsItemGroup* preview_ = nullptr;
  int preview_particles_ = 0;
  std::map<int, ObjectItem*> objects_;
  std::map<int, RoomItem*> rooms_;
  std::map<int, RoomLabel*> labels_;
  std::map<int, SignItem*> signs_;
  std::vector<HandleItem*> handles_;
  std::set<std::string> hidden_classes_;
};

}  // namespace floorcue::editor
