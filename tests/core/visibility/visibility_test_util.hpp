#pragma once

// Small hand-drawn maps for visibility tests.

#include <string>
#include <vector>

#include "core/map/semantic_map.hpp"

namespace floorcue::test {

// A one-level map from text rows: '#' occupied, '?' unknown, anything else free. Row 0 is the
// top image row. 0.1 m per cell, origin (0, 0); the paper's classes.
inline SemanticMap text_map(const std::vector<std::string>& rows, double resolution_m_per_px = 0.1) {
  SemanticMap map;
  map.name = "text";
  map.classes = default_classes();
  map.categories = default_categories();
  Level level;
  level.id = "0";
  level.floor_plan.params.resolution_m_per_px = resolution_m_per_px;
  const int h = static_cast<int>(rows.size());
  const int w = static_cast<int>(rows.front().size());
  level.floor_plan.grid = OccupancyGrid(w, h, resolution_m_per_px, {0.0, 0.0}, 0);
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const char ch = rows[static_cast<size_t>(r)][static_cast<size_t>(c)];
      level.floor_plan.grid.set_value(c, r, ch == '#' ? int8_t{100} : ch == '?' ? int8_t{-1} : int8_t{0});
    }
  }
  map.levels.push_back(std::move(level));
  return map;
}

// The rectangle in metres covering cells [c0, c1] x [r0, r1] (inclusive) of the map's grid.
inline Rect cells_rect(const SemanticMap& map, int c0, int r0, int c1, int r1) {
  const OccupancyGrid& g = map.levels[0].floor_plan.grid;
  const Point2 lo = g.corner(c0, r1 + 1);
  const Point2 hi = g.corner(c1 + 1, r0);
  return {lo.x(), lo.y(), hi.x(), hi.y()};
}

inline int add_object(SemanticMap& map, const std::string& cls, int c0, int r0, int c1, int r1) {
  const int id = map.next_object_id();
  map.levels[0].objects.push_back({id, cls, cells_rect(map, c0, r0, c1, r1)});
  return id;
}

}  // namespace floorcue::test
