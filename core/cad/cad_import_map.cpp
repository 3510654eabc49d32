// The second half of import_cad_drawing: from the wall mask to rooms, objects and the map.

#include <cmath>

#include <opencv2/core.hpp>

#include "core/cad/cad_doors.hpp"
#include "core/cad/cad_floor.hpp"
#include "core/cad/cad_import_steps.hpp"
#include "core/map/room_segmentation.hpp"

namespace floorcue::cad_steps {

namespace {

// Door objects go in their wall openings; the openings close the building and cut rooms apart.
std::vector<Rect> place_objects(const CadImportOptions& o, const std::vector<PlacedInsert>& placed,
                                const cv::Mat& walls, const OccupancyGrid& frame, cv::Mat& doors,
                                CadImportResult& result) {
  std::vector<Rect> rects;
  CellPainter door_painter(frame, doors);
  for (const PlacedInsert& p : placed) {
    if (!p.door) {
      rects.push_back(p.box_m);
      ++result.summary.fixtures;
      continue;
    }
    ++result.summary.doors;
    const std::optional<Rect> gap = find_door_gap(walls, frame, p.box_m, o.door_gap);
    if (gap) {
      door_painter.rect(*gap);
      rects.push_back(*gap);
      continue;
    }
    ++result.summary.doors_not_in_gap;
    Diagnostic d = finding(p.what + " is in no wall opening; its object covers " +
                           (p.insert != nullptr ? "the block's outline" : "the line from hinge to jamb"));
    d.x_m = p.box_m.center().x();
    d.y_m = p.box_m.center().y();
    result.warnings.push_back(d);
    rects.push_back(p.box_m);
  }
  return rects;
}

void make_rooms(const CadImportOptions& o, const Classified& c, const cv::Mat& doors, CadImportResult& result) {
  Level& level = result.map.levels.front();
  OccupancyGrid closed = level.floor_plan.grid;  // door openings shut: every door separates rooms
  for (int r = 0; r < closed.height_px(); ++r)
    for (int col = 0; col < closed.width_px(); ++col)
      if (doors.at<uint8_t>(r, col) != 0) closed.set_value(col, r, 100);
  RoomSegmentation seg = segment_rooms(closed, o.rooms);
  level.rooms = std::move(seg.rooms);
  std::vector<CadRoomArea> areas;
  name_rooms(level.rooms, seg.labels, level.floor_plan.grid, c.labels, o.label_reach_m, result.warnings, &areas);
  for (Room& room : level.rooms) {
    room.category = category_for_name(room.name, result.map.categories);
    CadImportedRoom record{room.id, room.name};
    for (const CadRoomArea& a : areas) {
      if (a.room_id != room.id) continue;
      record.area_m2 = a.area_m2;
      record.area_text = a.text;
      ++result.summary.rooms_with_area;
    }
    result.source.rooms.push_back(record);
    if (!room.name.empty()) ++result.summary.named_rooms;
  }
  result.summary.rooms = static_cast<int>(level.rooms.size());
}

void add_objects(const std::vector<PlacedInsert>& placed, const std::vector<Rect>& rects, CadImportResult& result) {
  Level& level = result.map.levels.front();
  for (size_t i = 0; i < placed.size(); ++i) {
    const std::string& cls = placed[i].class_name;
    if (result.map.find_class(cls) == nullptr) result.map.classes.push_back(default_class_for(cls));
    const int id = static_cast<int>(i) + 1;
    level.objects.push_back({id, cls, rects[i]});
    result.source.objects.push_back({id, placed[i].handle, cls, rects[i]});
  }
}

}  // namespace

void finish_import(const CadImportOptions& o, const std::vector<PlacedInsert>& placed, const Classified& c,
                   cv::Mat& walls, double s, CadImportResult& result) {
  Level& level = result.map.levels.front();
  const OccupancyGrid frame = level.floor_plan.grid;
  cv::Mat doors;
  const std::vector<Rect> rects = place_objects(o, placed, walls, frame, doors, result);

  cv::Mat barriers = doors.clone();
  CellPainter barrier_painter(frame, barriers);
  for (const CadEntity* e : c.door_lines) paint(barrier_painter, *e, s, true);
  const cv::Mat outside = outside_cells(walls, barriers);
  result.summary.cavity_cells = fill_cavities(walls, outside, o.cavity_max_width_m, frame.resolution_m_per_px());
  level.floor_plan.grid = floor_plan_grid(frame, walls, outside);

  const cv::Mat free_inside = (walls == 0) & (outside == 0);
  if (cv::countNonZero(free_inside) == 0) {
    result.warnings.push_back(finding(
        "no free space inside the building: the outside reaches every free cell. Is there an opening in the outer "
        "walls without a door block (or a window not on a wall layer)?"));
  }
  make_rooms(o, c, doors, result);
  add_objects(placed, rects, result);
  result.doors_mask = doors;
}

}  // namespace floorcue::cad_steps
