#include "tests/core/lint/lint_test_maps.hpp"

namespace floorcue::test {

void fill_cells(OccupancyGrid& grid, int c0, int r0, int c1, int r1, int8_t value) {
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) grid.set_value(c, r, value);
  }
}

Rect cell_rect(const OccupancyGrid& grid, int c0, int r0, int c1, int r1) {
  const Point2 top_left = grid.corner(c0, r0);
  const Point2 bottom_right = grid.corner(c1 + 1, r1 + 1);
  return {top_left.x(), bottom_right.y(), bottom_right.x(), top_left.y()};
}

Polygon cell_polygon(const OccupancyGrid& grid, int c0, int r0, int c1, int r1) {
  const Rect r = cell_rect(grid, c0, r0, c1, r1);
  return {{r.x_min_m, r.y_min_m}, {r.x_max_m, r.y_min_m}, {r.x_max_m, r.y_max_m}, {r.x_min_m, r.y_max_m}};
}

SemanticMap two_rooms() {
  SemanticMap map;
  map.name = "two rooms";
  map.classes = default_classes();
  map.categories = default_categories();
  Level level;
  level.id = "0";
  level.floor_plan.image = "two_rooms.pgm";
  level.floor_plan.params.resolution_m_per_px = kRes;
  OccupancyGrid grid(200, 100, kRes, Point2::Zero(), 0);
  fill_cells(grid, 0, 0, 199, 0, 100);
  fill_cells(grid, 0, 99, 199, 99, 100);
  fill_cells(grid, 0, 0, 0, 99, 100);
  fill_cells(grid, 199, 0, 199, 99, 100);
  fill_cells(grid, 100, 0, 100, 39, 100);
  fill_cells(grid, 100, 60, 100, 99, 100);
  level.rooms.push_back({1, "left", "office", cell_polygon(grid, 1, 1, 99, 98)});
  level.rooms.push_back({2, "right", "office", cell_polygon(grid, 101, 1, 198, 98)});
  level.objects.push_back({1, "door", cell_rect(grid, 99, 40, 101, 59)});
  level.objects.push_back({2, "table", cell_rect(grid, 20, 20, 50, 40)});
  level.objects.push_back({3, "plant", cell_rect(grid, 180, 80, 190, 90)});
  level.floor_plan.grid = std::move(grid);
  map.levels.push_back(std::move(level));
  return map;
}

std::vector<std::string> rules_of(const LintReport& report) {
  std::vector<std::string> out;
  for (const Diagnostic& d : report.findings) out.push_back(d.rule);
  return out;
}

std::vector<Diagnostic> findings_of(const LintReport& report, std::string_view rule) {
  std::vector<Diagnostic> out;
  for (const Diagnostic& d : report.findings) {
    if (d.rule == rule) out.push_back(d);
  }
  return out;
}

LintReport lint(const SemanticMap& map, const LintConfig& config) { return lint_map(map, config); }

}  // namespace floorcue::test
