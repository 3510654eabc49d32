#pragma once

// A seeded generator of office-like floor plans with objects, for visibility tests and the
// benchmark (header-only: the benchmark links floorcue_core only).
//
// Rows of rooms alternate with corridors; 2-pixel walls with door gaps (a door object over each
// gap it keeps), some rooms split by 1-pixel diagonal walls (8-connected, to exercise the
// corner rule) or holding unknown pillars; objects of every paper class, dynamic ones included,
// some stored inverted (as dragged), some on walls, some half outside the grid and one buried in
// the unknown border where nothing can see it.

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "core/map/semantic_map.hpp"

namespace floorcue::test {

struct BuildingSpec {
  int width_px = 320;
  int height_px = 240;
  int objects = 80;
  uint64_t seed = 1;
  double resolution_m_per_px = 0.05;
};

namespace building_detail {

struct Box {
  int c0, r0, c1, r1;  // inclusive cells
};

class Painter {
 public:
  explicit Painter(OccupancyGrid& g) : g_(g) {}
  void fill(const Box& b, int8_t v) {
    for (int r = std::max(b.r0, 0); r <= std::min(b.r1, g_.height_px() - 1); ++r) {
      for (int c = std::max(b.c0, 0); c <= std::min(b.c1, g_.width_px() - 1); ++c) g_.set_value(c, r, v);
    }
  }
  // 1-pixel 8-connected line (Bresenham).
  void line(int c0, int r0, int c1, int r1, int8_t v) {
    const int dc = std::abs(c1 - c0);
    const int dr = -std::abs(r1 - r0);
    const int sc = c0 < c1 ? 1 : -1;
    const int sr = r0 < r1 ? 1 : -1;
    int err = dc + dr;
    for (;;) {
      if (g_.contains(c0, r0)) g_.set_value(c0, r0, v);
      if (c0 == c1 && r0 == r1) return;
      const int e2 = 2 * err;
      if (e2 >= dr) {
        err += dr;
        c0 += sc;
      }
      if (e2 <= dc) {
        err += dc;
        r0 += sr;
      }
    }
  }

 private:
  OccupancyGrid& g_;
};

inline Rect rect_of(const OccupancyGrid& g, const Box& b, bool inverted) {
  const Point2 lo = g.corner(b.c0, b.r1 + 1);
  const Point2 hi = g.corner(b.c1 + 1, b.r0);
  if (inverted) return {hi.x(), hi.y(), lo.x(), lo.y()};
  return {lo.x(), lo.y(), hi.x(), hi.y()};
}

struct Layout {
  std::vector<Box> doors;  // wall gaps
  std::vector<Box> rooms;  // free interiors
};

inline int uniform(std::mt19937_64& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

// One row of rooms between rows top..bottom (walls included), with doors into the corridor below.
inline void room_row(Painter& p, std::mt19937_64& rng, Layout& out, int left, int right, int top, int bottom) {
  int c = left;
  while (c < right - 40) {
    const int next = std::min(right, c + uniform(rng, 50, 150));
    const Box room{c + 2, top + 2, next - 1, bottom - 1};
    p.fill({next, top, next + 1, bottom + 1}, 100);  // wall on the right of the room
    out.rooms.push_back(room);
    const int door_w = uniform(rng, 12, 20);
    const int door_c = uniform(rng, room.c0 + 2, std::max(room.c0 + 2, room.c1 - door_w - 2));
    const Box gap{door_c, bottom, door_c + door_w - 1, bottom + 1};
    p.fill(gap, 0);
    out.doors.push_back(gap);
    if (uniform(rng, 0, 3) == 0 && next < right - 40) {  // a door to the next room
      const int dr = uniform(rng, room.r0 + 2, std::max(room.r0 + 2, room.r1 - 18));
      const Box side{next, dr, next + 1, dr + 14};
      p.fill(side, 0);
      out.doors.push_back(side);
    }
    const int feature = uniform(rng, 0, 5);
    if (feature == 0) p.line(room.c0 + 5, room.r0 + 5, room.c1 - 5, room.r1 - 12, 100);  // diagonal wall
    if (feature == 1) p.fill({room.c0 + 10, room.r0 + 10, room.c0 + 14, room.r0 + 14}, -1);  // unknown pillar
    c = next;
  }
}

inline Layout draw_building(OccupancyGrid& g, std::mt19937_64& rng) {
  Painter p(g);
  const int w = g.width_px();
  const int h = g.height_px();
  const int left = 4;
  const int right = w - 6;
  p.fill({left, 4, right + 1, h - 5}, 100);  // outer walls
  p.fill({left + 2, 6, right - 1, h - 7}, 0);
  Layout out;
  int top = 4;
  while (top < h - 60) {
    const int bottom = std::min(h - 7, top + uniform(rng, 60, 130));
    p.fill({left, bottom, right + 1, bottom + 1}, 100);  // wall between the rooms and the corridor
    room_row(p, rng, out, left, right, top, bottom);
    top = bottom + uniform(rng, 20, 36);  // corridor
    if (top < h - 60) p.fill({left, top, right + 1, top + 1}, 100);
  }
  return out;
}

}  // namespace building_detail

inline SemanticMap synthetic_building(const BuildingSpec& spec) {
  using namespace building_detail;
  std::mt19937_64 rng(spec.seed);
  SemanticMap map;
  map.name = "synthetic";
  map.classes = default_classes();
  map.categories = default_categories();
  Level level;
  level.id = "0";
  level.floor_plan.image = "synthetic.png";
  level.floor_plan.params.resolution_m_per_px = spec.resolution_m_per_px;
  level.floor_plan.params.origin_x_m = -3.0;
  level.floor_plan.params.origin_y_m = -2.0;
  OccupancyGrid& g = level.floor_plan.grid;
  g = OccupancyGrid(spec.width_px, spec.height_px, spec.resolution_m_per_px, {-3.0, -2.0}, -1);
  const Layout layout = draw_building(g, rng);
  int id = 1;
  auto add = [&](const std::string& cls, const Box& b) {
    level.objects.push_back({id++, cls, rect_of(g, b, uniform(rng, 0, 4) == 0)});
  };
  if (spec.objects > 0) add("storage", {0, 0, 2, 2});  // in the unknown border: never visible
  for (const Box& d : layout.doors) {
    if (static_cast<int>(level.objects.size()) * 2 >= spec.objects) break;
    add("door", {d.c0, d.r0 - 1, d.c1, d.r1 + 1});
  }
  const std::vector<std::string> classes = {"table", "whiteboard", "sink", "plant", "drawers", "chair",
                                            "sofa",  "storage",    "oven", "desk",  "person",  "extinguisher"};
  while (static_cast<int>(level.objects.size()) < spec.objects && !layout.rooms.empty()) {
    const Box& room = layout.rooms[static_cast<size_t>(uniform(rng, 0, static_cast<int>(layout.rooms.size()) - 1))];
    const std::string& cls = classes[static_cast<size_t>(uniform(rng, 0, static_cast<int>(classes.size()) - 1))];
    const int bw = uniform(rng, 3, 24);
    const int bh = uniform(rng, 3, 16);
    const int c0 = uniform(rng, room.c0 - 3, std::max(room.c0 - 3, room.c1 - bw + 3));
    const int r0 = uniform(rng, room.r0 - 3, std::max(room.r0 - 3, room.r1 - bh + 3));
    add(cls, {c0, r0, c0 + bw - 1, r0 + bh - 1});  // may overlap walls: objects drawn on them
  }
  if (spec.objects > 2) add("plant", {g.width_px() - 3, 20, g.width_px() + 5, 30});  // half outside
  map.levels.push_back(std::move(level));
  return map;
}

}  // namespace floorcue::test
