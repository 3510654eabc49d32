#pragma once

#include <QGraphicsLineItem>
#include <QGraphicsPathItem>
#include <QGraphicsPolygonItem>
#include <QGraphicsRectItem>
#include <QGraphicsSimpleTextItem>

#include "core/map/semantic_map.hpp"

namespace floorcue::editor {

// Z order of the scene's layers.
namespace z {
inline constexpr double kFloorPlan = 0;
inline constexpr double kRooms = 1;
inline constexpr double kObjects = 2;  // + a little per object: small objects above big ones
inline constexpr double kSigns = 8;    // on their walls, over every object
inline constexpr double kLabels = 9;
inline constexpr double kOverlay = 10;
inline constexpr double kHandles = 20;
}  // namespace z

// One object rectangle, filled with its class colour; a LiDAR obstacle (its class's
// lidar_obstacle flag) gets an outline three times as thick, as in `floorcue render`.
// Display only: the tools decide what a click means and the document decides what the
// object is.
class ObjectItem final : public QGraphicsRectItem {
 public:
  explicit ObjectItem(int id);
  [[nodiscard]] int id() const { return id_; }
  void update_from(const Object& object, const QColor& color, bool lidar_obstacle = false);
  void set_highlighted(bool selected);
  [[nodiscard]] bool lidar_obstacle() const { return lidar_obstacle_; }

 private:
  int id_;
  QColor color_;
  bool lidar_obstacle_ = false;
  bool highlighted_ = false;
};

// One room's region, tinted by category.
class RoomItem final : public QGraphicsPolygonItem {
 public:
  explicit RoomItem(int id);
  [[nodiscard]] int id() const { return id_; }
  void update_from(const Room& room, const QColor& tint);
  void set_highlighted(bool selected);

 private:
  int id_;
  QColor tint_;
  bool highlighted_ = false;
};

// A room's name at the centre of its region, above the objects so it is never hidden.
class RoomLabel final : public QGraphicsSimpleTextItem {
 public:
  RoomLabel();
  void update_from(const Room& room);
};

// One sign as `floorcue render` draws it: a thick plaque along its wall and an arrow the way it
// faces (core/render/map_render.cpp), in the renderer's sign colour; selected, in the selection
// blue. Its length along the wall and the arrow's are the renderer's too.
class SignItem final : public QGraphicsPathItem {
 public:
  static constexpr double kHalfWidthM = 0.2;
  static constexpr double kArrowM = 0.45;
  explicit SignItem(int id);
  [[nodiscard]] int id() const { return id_; }
  void update_from(const Sign& sign);
  void set_highlighted(bool selected);
  // Whether a scene point is within `tolerance_m` of the plaque or the arrow's shaft.
  [[nodiscard]] bool hit(const QPointF& scene_pos, double tolerance_m) const;

 private:
  int id_;
  QGraphicsLineItem* plaque_;
  QLineF shaft_;
  bool highlighted_ = false;
};

// A grab handle drawn the same size in pixels at every zoom.
class HandleItem final : public QGraphicsRectItem {
 public:
  static constexpr double kSizePx = 8;
  explicit HandleItem(QGraphicsItem* parent = nullptr);
};

// Display colour of a class (grey for an unknown one) and tint of a room category.
[[nodiscard]] QColor class_color(const SemanticMap& map, const std::string& class_name);
[[nodiscard]] QColor category_tint(const SemanticMap& map, const std::string& category);
// The colour signs are drawn in (as `floorcue render` draws them).
[[nodiscard]] QColor sign_color();

}  // namespace floorcue::editor
