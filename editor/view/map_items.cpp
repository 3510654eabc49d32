#include "editor/view/map_items.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include <QBrush>
#include <QFont>
#include <QPainterPath>
#include <QPen>

#include "core/render/map_render.hpp"
#include "editor/view/scene_coords.hpp"

namespace floorcue::editor {

namespace {

QPen cosmetic_pen(const QColor& color, double width_px, Qt::PenStyle style = Qt::SolidLine) {
  QPen pen(color, width_px, style);
  pen.setCosmetic(true);
  return pen;
}

const QColor kSignBlue(kSignColor.r, kSignColor.g, kSignColor.b);  // as floorcue render draws signs
const QColor kSelectionBlue(20, 110, 255);

double distance_to_segment(const QPointF& p, const QLineF& segment) {
  const QPointF d = segment.p2() - segment.p1();
  const double length2 = QPointF::dotProduct(d, d);
  const double t =
      length2 <= 0 ? 0.0 : std::clamp(QPointF::dotProduct(p - segment.p1(), d) / length2, 0.0, 1.0);
  const QPointF foot = segment.p1() + t * d;
  return std::hypot(p.x() - foot.x(), p.y() - foot.y());
}

// Centre of mass of the polygon's area, or of its vertices when the area vanishes.
QPointF label_point(const QPolygonF& polygon) {
  double area2 = 0;
  QPointF c;
  for (int i = 0; i < polygon.size(); ++i) {
    const QPointF& a = polygon[i];
    const QPointF& b = polygon[(i + 1) % polygon.size()];
    const double cross = a.x() * b.y() - b.x() * a.y();
    area2 += cross;
    c += (a + b) * cross;
  }
  if (std::abs(area2) < 1e-12) return polygon.boundingRect().center();
  return c / (3.0 * area2);
}

}  // namespace

ObjectItem::ObjectItem(int id) : id_(id) { setZValue(z::kObjects); }

void ObjectItem::update_from(const Object& object, const QColor& color, bool lidar_obstacle) {
  const QRectF r = to_scene(object.rect);
  setRect(r);
  color_ = color;
  lidar_obstacle_ = lidar_obstacle;
  // Small objects above big ones, so a chair on a table can still be clicked.
  setZValue(z::kObjects + 1.0 / (1.0 + r.width() * r.height()));
  set_highlighted(highlighted_);
}

void ObjectItem::set_highlighted(bool selected) {
  highlighted_ = selected;
  QColor fill = color_;
  fill.setAlpha(selected ? 170 : 110);
  setBrush(fill);
  // kObstacleOutline (core/render/map_render.hpp) times the normal outline for LiDAR obstacles.
  const double outline_px = lidar_obstacle_ ? kObstacleOutline * 1.2 : 1.2;
  setPen(selected ? cosmetic_pen(QColor(20, 110, 255), 2.5) : cosmetic_pen(color_.darker(160), outline_px));
}

RoomItem::RoomItem(int id) : id_(id) { setZValue(z::kRooms); }

void RoomItem::update_from(const Room& room, const QColor& tint) {
  QPolygonF polygon;
  for (const Point2& p : room.region) polygon << to_scene(p);
  setPolygon(polygon);
  tint_ = tint;
  set_highlighted(highlighted_);
}

RoomLabel::RoomLabel() {
  setFlag(QGraphicsItem::ItemIgnoresTransformations);
  setZValue(z::kLabels);
  QFont f = font();
  f.setPointSizeF(8.5);
  setFont(f);
  setBrush(QColor(30, 30, 30));
}

void RoomLabel::update_from(const Room& room) {
  setText(room.name.empty() ? QStringLiteral("#%1").arg(room.id) : QString::fromStdString(room.name));
  QPolygonF polygon;
  for (const Point2& p : room.region) polygon << to_scene(p);
  setVisible(!polygon.isEmpty());
  // Centred on the region's centre of mass; the offset is in pixels (the item ignores zoom).
  const QRectF text = boundingRect();
  setPos(polygon.isEmpty() ? QPointF() : label_point(polygon));
  setTransform(QTransform::fromTranslate(-text.width() / 2, -text.height() / 2));
}

void RoomItem::set_highlighted(bool selected) {
  highlighted_ = selected;
  QColor fill = tint_;
  fill.setAlpha(selected ? 95 : 50);
  setBrush(fill);
  setPen(selected ? cosmetic_pen(QColor(20, 110, 255), 2.5)
                  : cosmetic_pen(tint_.darker(170), 1.0, Qt::DashLine));
}

SignItem::SignItem(int id) : id_(id), plaque_(new QGraphicsLineItem(this)) { setZValue(z::kSigns); }

void SignItem::update_from(const Sign& sign) {
  const Point2 facing(std::cos(sign.facing_rad), std::sin(sign.facing_rad));
  const Point2 along(-facing.y(), facing.x());
  plaque_->setLine(
      QLineF(to_scene(sign.position - kHalfWidthM * along), to_scene(sign.position + kHalfWidthM * along)));
  shaft_ = QLineF(to_scene(sign.position), to_scene(sign.position + kArrowM * facing));
  // The arrow head: two barbs a quarter of the shaft long, 30 degrees off it.
  const Point2 tip = sign.position + kArrowM * facing;
  QPainterPath path;
  path.moveTo(shaft_.p1());
  path.lineTo(shaft_.p2());
  for (const double side : {1.0, -1.0}) {
    const double a = sign.facing_rad + side * 2.618;  // 150 degrees: back along the shaft
    path.moveTo(shaft_.p2());
    path.lineTo(to_scene(tip + 0.25 * kArrowM * Point2(std::cos(a), std::sin(a))));
  }
  setPath(path);
  set_highlighted(highlighted_);
}

void SignItem::set_highlighted(bool selected) {
  highlighted_ = selected;
  const QColor color = selected ? kSelectionBlue : kSignBlue;
  // Three times the arrow's width, as the renderer draws the plaque.
  QPen plaque = cosmetic_pen(color, selected ? 7.5 : 4.5);
  plaque.setCapStyle(Qt::FlatCap);  // as long as the sign, not a pen width more
  plaque_->setPen(plaque);
  setPen(cosmetic_pen(color, selected ? 2.5 : 1.5));
}

bool SignItem::hit(const QPointF& scene_pos, double tolerance_m) const {
  return distance_to_segment(scene_pos, plaque_->line()) <= tolerance_m ||
         distance_to_segment(scene_pos, shaft_) <= tolerance_m;
}

HandleItem::HandleItem(QGraphicsItem* parent) : QGraphicsRectItem(parent) {
  setFlag(QGraphicsItem::ItemIgnoresTransformations);
  setRect(-kSizePx / 2, -kSizePx / 2, kSizePx, kSizePx);
  setBrush(Qt::white);
  setPen(cosmetic_pen(QColor(20, 110, 255), 1.5));
  setZValue(z::kHandles);
}

QColor class_color(const SemanticMap& map, const std::string& class_name) {
  const ObjectClass* c = map.find_class(class_name);
  if (c == nullptr) return {128, 128, 128};
  return {c->color.r, c->color.g, c->color.b};
}

QColor sign_color() { return kSignBlue; }

QColor category_tint(const SemanticMap& map, const std::string& category) {
  // Qualitative palette (ColorBrewer Set2), one colour per category index.
  static const QColor kPalette[] = {{102, 194, 165}, {252, 141, 98}, {141, 160, 203}, {231, 138, 195},
                                    {166, 216, 84},  {255, 217, 47}, {229, 196, 148}, {179, 179, 179}};
  const int index = map.category_index(category);
  if (index < 0) return {150, 150, 150};
  return kPalette[static_cast<size_t>(index) % std::size(kPalette)];
}

}  // namespace floorcue::editor
