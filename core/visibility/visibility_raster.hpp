#pragma once

#include <compare>
#include <cstdint>
#include <tuple>
#include <vector>

#include "core/map/occupancy_grid.hpp"
#include "core/map/semantic_map.hpp"

namespace floorcue {

// Inclusive box of grid cells [col_min, col_max] x [row_min, row_max]; empty when min > max.
struct GridBox {
  int col_min = 0;
  int row_min = 0;
  int col_max = -1;
  int row_max = -1;
  [[nodiscard]] bool empty() const { return col_min > col_max || row_min > row_max; }
  [[nodiscard]] bool contains(int col, int row) const {
    return col >= col_min && col <= col_max && row >= row_min && row <= row_max;
  }
  friend bool operator==(const GridBox&, const GridBox&) = default;
};

// The cells an object rectangle covers: those whose interior overlaps the rectangle
// (normalized first, so a rectangle stored as dragged still counts); a rectangle of zero width
// or height covers the one column / row it lies on. A tolerance of 1e-6 cell keeps edges that
// lie on a cell boundary up to rounding from taking in the neighbouring cell. Clipped to the
// grid; empty when the rectangle lies outside it or is not finite.
[[nodiscard]] GridBox footprint_cells(const OccupancyGrid& grid, const Rect& rect);

// Which class has an object rectangle on which cells (the part of a level the visibility
// depends on besides the grid). Sorted; compared to spot what an edit changed.
struct Footprint {
  int slot = 0;  // ClassSlots slot
  GridBox box;
  friend auto operator<=>(const Footprint& a, const Footprint& b) {
    return std::tie(a.slot, a.box.col_min, a.box.row_min, a.box.col_max, a.box.row_max) <=>
           std::tie(b.slot, b.box.col_min, b.box.row_min, b.box.col_max, b.box.row_max);
  }
  friend bool operator==(const Footprint&, const Footprint&) = default;
};

// Which classes the visibility model holds (paper Sec. III-E: dynamic classes are not semantic
// cues, so they are left out) and the bit ("slot") each gets in a cell label.
struct ClassSlots {
  static constexpr int kMaxSlots = 63;  // bit 63 of a CellLabel marks a blocking cell
  std::vector<int> slot_of_class;       // per SemanticMap::classes index; -1 = not modelled
  std::vector<int> class_of_slot;       // inverse

  // Every non-dynamic class, in the map's order. Throws floorcue::Error beyond kMaxSlots.
  [[nodiscard]] static ClassSlots of(const SemanticMap& map);
  [[nodiscard]] int slots() const { return static_cast<int>(class_of_slot.size()); }
  // Slot of the class named `name`, -1 when it is unknown or dynamic.
  [[nodiscard]] int slot_of_name(const SemanticMap& map, const std::string& name) const;
  friend bool operator==(const ClassSlots&, const ClassSlots&) = default;
};

// What a ray needs to know about a cell: bit s = an object of slot s covers it; kBlockedLabel =
// the cell is occupied or unknown (paper Sec. III-D: rays stop there).
using CellLabel = uint64_t;
inline constexpr CellLabel kBlockedLabel = CellLabel{1} << 63;

// The per-level input of the ray caster: cell labels and a skip field. skip(c) is the
// Chebyshev distance (capped at 255) from free cell c to the nearest "seed", a cell that has an
// 8-neighbour (or the grid edge) with another label; it is 0 for blocked cells. Every cell
// closer to c than skip(c) has c's label (a king's path to a cell with another label would pass
// a seed first), so a ray may cross that square without looking at its cells.
struct VisibilityRaster {
  int width = 0;
  int height = 0;
  std::vector<CellLabel> labels;
  std::vector<uint8_t> skip;

  // Labels from the grid's cell states and the footprints (slot, cell box) of the objects of
  // modelled classes, then the skip field.
  [[nodiscard]] static VisibilityRaster build(const OccupancyGrid& grid, const std::vector<Footprint>& footprints);
  [[nodiscard]] size_t index(int col, int row) const {
    return static_cast<size_t>(row) * static_cast<size_t>(width) + static_cast<size_t>(col);
  }
  [[nodiscard]] bool contains(int col, int row) const {
    return col >= 0 && row >= 0 && col < width && row < height;
  }
  [[nodiscard]] bool blocked(int col, int row) const { return (labels[index(col, row)] & kBlockedLabel) != 0; }
};

// Recomputes the skip field of `raster` from its labels (exposed for tests).
void compute_skip_field(VisibilityRaster& raster);

}  // namespace floorcue
