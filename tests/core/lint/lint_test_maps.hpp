#pragma once

#include <string>
#include <vector>

#include "core/lint/lint.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue::test {

// Small maps built in code for the golden rule tests: 0.05 m cells, origin (0, 0), so cell
// (c, r) of an H-row grid spans x in [c, c+1) * 0.05 and y in [H-1-r, H-r) * 0.05.
inline constexpr double kRes = 0.05;

void fill_cells(OccupancyGrid& grid, int c0, int r0, int c1, int r1, int8_t value);  // inclusive
// World rectangle / polygon covering cells [c0..c1] x [r0..r1].
[[nodiscard]] Rect cell_rect(const OccupancyGrid& grid, int c0, int r0, int c1, int r1);
[[nodiscard]] Polygon cell_polygon(const OccupancyGrid& grid, int c0, int r0, int c1, int r1);

// Two rooms side by side: a 200 x 100 cell floor (10 m x 5 m) with a one-cell outer wall and
// a wall in column 100 with a 1 m door gap in rows 40..59. Room 1 ("left", office) covers the
// free cells left of the wall, room 2 ("right", office) those right of it. Objects: a door
// (id 1) in the gap, a table (id 2) in the left room, a plant (id 3) in the right room. It
// lints clean with the default configuration.
[[nodiscard]] SemanticMap two_rooms();

// Rule ids of the findings, in report order.
[[nodiscard]] std::vector<std::string> rules_of(const LintReport& report);
// Findings of one rule.
[[nodiscard]] std::vector<Diagnostic> findings_of(const LintReport& report, std::string_view rule);
// Lints with the default configuration.
[[nodiscard]] LintReport lint(const SemanticMap& map, const LintConfig& config = {});

}  // namespace floorcue::test
