#pragma once

// The plain ray-marching reference of the visibility model (paper Sec. III-D), written
// independently of core/visibility/ on purpose: floating-point Amanatides-Woo traversal from
// each free cell's centre, one cell at a time, no skipping, no integer tricks, its own
// rasterization of the object rectangles.

#include <cstdint>
#include <vector>

#include "core/map/semantic_map.hpp"
#include "core/visibility/bin_mask.hpp"

namespace floorcue::test {

struct ReferenceVisibility {
  int width = 0;
  int height = 0;
  int bins = 0;
  int classes = 0;
  std::vector<BinMask> masks;  // [(row * width + col) * classes + class_index]

  [[nodiscard]] const BinMask& at(int col, int row, int class_index) const {
    return masks[(static_cast<size_t>(row) * static_cast<size_t>(width) + static_cast<size_t>(col)) *
                     static_cast<size_t>(classes) +
                 static_cast<size_t>(class_index)];
  }
};

[[nodiscard]] ReferenceVisibility reference_visibility(const SemanticMap& map, size_t level_index, int bins,
                                                       double max_range_m);

// Comparison of a visibility map with the reference over every (free cell, modelled class,
// bin) entry.
struct Agreement {
  int64_t entries = 0;
  int64_t mismatches = 0;
  int64_t visible_in_reference = 0;  // entries the reference marks visible
  [[nodiscard]] double fraction() const {
    return entries == 0 ? 1.0 : 1.0 - static_cast<double>(mismatches) / static_cast<double>(entries);
  }
};

}  // namespace floorcue::test
