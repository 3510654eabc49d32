#pragma once

#include <string>

#include "core/map/semantic_map.hpp"

namespace floorcue {

// Room tint of the category with index `index` in SemanticMap::categories: a fixed palette,
// repeating after its 8 entries; index < 0 (a category the map does not list) gives grey.
[[nodiscard]] Rgb category_color(int index);

// Display colour of a class: the map's own entry, or default_class_for(name)'s for a class
// the map does not list.
[[nodiscard]] Rgb class_color(const SemanticMap& map, const std::string& class_name);

}  // namespace floorcue
