#pragma once

#include <string>
#include <vector>

#include "core/map/semantic_map.hpp"
#include "core/visibility/bin_mask.hpp"
#include "core/visibility/visibility_map.hpp"

namespace floorcue {

// Per-object visibility, computed on demand with the same rays as VisibilityMap (so an object
// of a modelled class is reported in bin k exactly when the map has its class in bin k, unless
// another object of the class covers the same cells). For the editor ("what can the robot see
// from here") and lint ("objects never visible from any free cell").
//
// Objects of dynamic classes are included here when asked for (they are real objects, only not
// semantic cues, paper Sec. III-E); like all objects they do not block rays. Objects whose class
// the map does not list are treated like dynamic ones.

struct VisibleObject {
  int object_id = 0;
  std::string class_name;
  BinMask bins;  // bins in which a ray from the cell reaches the object
};

// The objects a ray of some bin from free cell (col, row) of level `level_index` reaches, by
// increasing id (empty for a cell that is not free or is outside the grid).
[[nodiscard]] std::vector<VisibleObject> objects_visible_from(const SemanticMap& map, size_t level_index,
                                                              const VisibilityConfig& config, int col, int row,
                                                              bool include_dynamic = false);

// How much of the level sees one object.
struct ObjectReach {
  int object_id = 0;
  int cells = 0;  // free cells that see it in at least one bin
  int pairs = 0;  // (free cell, bin) pairs whose ray reaches it
};

// Reach of every object of the level with a footprint on the grid (all classes), in the
// level's object order. Cost: per object, the strip each bin's rays sweep back from it.
[[nodiscard]] std::vector<ObjectReach> object_reach(const SemanticMap& map, size_t level_index,
                                                    const VisibilityConfig& config);

// Ids of the level's objects that no ray from any free cell reaches (objects whose rectangle
// lies off the grid included), in the level's order. Stops looking at an object as soon as one
// cell sees it, trying the cells next to it first, so objects that are visible cost little.
[[nodiscard]] std::vector<int> never_visible_objects(const SemanticMap& map, size_t level_index,
                                                     const VisibilityConfig& config);

}  // namespace floorcue
