#include "core/visibility/visibility_raster.hpp"

#include <algorithm>
#include <cmath>

#include "core/common/error.hpp"

namespace floorcue {

namespace {

constexpr double kEdgeTolerance_px = 1e-6;
constexpr double kCoordinateLimit_px = 1e9;  // keeps the integer casts defined

int to_cell(double v) { return static_cast<int>(std::clamp(v, -kCoordinateLimit_px, kCoordinateLimit_px)); }

// Cells [first, last] whose interior overlaps the pixel interval [a, b] (a <= b).
std::pair<int, int> cell_span(double a, double b) {
  const int first = to_cell(std::floor(a + kEdgeTolerance_px));
  const int last = std::max(first, to_cell(std::ceil(b - kEdgeTolerance_px)) - 1);
  return {first, last};
}

}  // namespace

GridBox footprint_cells(const OccupancyGrid& grid, const Rect& rect) {
  const Rect r = rect.normalized();
  if (!std::isfinite(r.x_min_m + r.x_max_m + r.y_min_m + r.y_max_m) || grid.empty()) return {};
  const Eigen::Vector2d top_left = grid.world_to_pixel({r.x_min_m, r.y_max_m});
  const Eigen::Vector2d bottom_right = grid.world_to_pixel({r.x_max_m, r.y_min_m});
  const auto [c0, c1] = cell_span(top_left.x(), bottom_right.x());
  const auto [r0, r1] = cell_span(top_left.y(), bottom_right.y());
  GridBox b{std::max(c0, 0), std::max(r0, 0), std::min(c1, grid.width_px() - 1),
            std::min(r1, grid.height_px() - 1)};
  return b.empty() ? GridBox{} : b;
}

ClassSlots ClassSlots::of(const SemanticMap& map) {
  ClassSlots s;
  s.slot_of_class.assign(map.classes.size(), -1);
  for (size_t c = 0; c < map.classes.size(); ++c) {
    if (map.classes[c].dynamic) continue;
    if (s.slots() == kMaxSlots) {
      throw Error("the visibility model holds at most " + std::to_string(kMaxSlots) +
                  " non-dynamic classes; the map has more (class '" + map.classes[c].name + "')");
    }
    s.slot_of_class[c] = s.slots();
    s.class_of_slot.push_back(static_cast<int>(c));
  }
  return s;
}

int ClassSlots::slot_of_name(const SemanticMap& map, const std::string& name) const {
  const int c = map.class_index(name);
  return c < 0 || c >= static_cast<int>(slot_of_class.size()) ? -1 : slot_of_class[static_cast<size_t>(c)];
}

VisibilityRaster VisibilityRaster::build(const OccupancyGrid& grid, const std::vector<Footprint>& footprints) {
  VisibilityRaster r;
  r.width = grid.width_px();
  r.height = grid.height_px();
  r.labels.resize(static_cast<size_t>(r.width) * static_cast<size_t>(r.height));
  const std::vector<int8_t>& values = grid.values();
  for (size_t i = 0; i < values.size(); ++i) {
    r.labels[i] = OccupancyGrid::classify(values[i]) == CellState::kFree ? 0 : kBlockedLabel;
  }
  for (const Footprint& f : footprints) {
    const GridBox& b = f.box;
    for (int row = b.row_min; row <= b.row_max; ++row) {
      for (int col = b.col_min; col <= b.col_max; ++col) r.labels[r.index(col, row)] |= CellLabel{1} << f.slot;
    }
  }
  compute_skip_field(r);
  return r;
}

namespace {

bool is_seed(const VisibilityRaster& r, int col, int row) {
  const CellLabel own = r.labels[r.index(col, row)];
  if ((own & kBlockedLabel) != 0) return true;
  for (int dr = -1; dr <= 1; ++dr) {
    for (int dc = -1; dc <= 1; ++dc) {
      if (!r.contains(col + dc, row + dr) || r.labels[r.index(col + dc, row + dr)] != own) return true;
    }
  }
  return false;
}

uint8_t plus_one(uint8_t d) { return d == 255 ? d : static_cast<uint8_t>(d + 1); }

}  // namespace

void compute_skip_field(VisibilityRaster& r) {
  r.skip.assign(r.labels.size(), 255);
  for (int row = 0; row < r.height; ++row) {
    for (int col = 0; col < r.width; ++col) {
      if (is_seed(r, col, row)) r.skip[r.index(col, row)] = 0;
    }
  }
  // Two-pass chamfer with unit weights on all 8 neighbours: exact for the Chebyshev metric.
  auto relax = [&r](int col, int row, int dc, int dr, uint8_t& d) {
    if (r.contains(col + dc, row + dr)) d = std::min(d, plus_one(r.skip[r.index(col + dc, row + dr)]));
  };
  for (int row = 0; row < r.height; ++row) {
    for (int col = 0; col < r.width; ++col) {
      uint8_t& d = r.skip[r.index(col, row)];
      if (d == 0) continue;
      relax(col, row, -1, 0, d);
      relax(col, row, -1, -1, d);
      relax(col, row, 0, -1, d);
      relax(col, row, 1, -1, d);
    }
  }
  for (int row = r.height - 1; row >= 0; --row) {
    for (int col = r.width - 1; col >= 0; --col) {
      uint8_t& d = r.skip[r.index(col, row)];
      if (d == 0) continue;
      relax(col, row, 1, 0, d);
      relax(col, row, 1, 1, d);
      relax(col, row, 0, 1, d);
      relax(col, row, -1, 1, d);
    }
  }
}

}  // namespace floorcue
