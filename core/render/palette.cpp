#include "core/render/palette.hpp"

#include <array>

namespace floorcue {

namespace {

// Saturated enough to tell apart at a light tint, distinct from the class colours' outlines.
// The first four follow the paper's categories: office, corridor, kitchen, reception.
constexpr std::array<Rgb, 8> kCategoryPalette = {{
    {66, 146, 198},   // blue
    {254, 178, 76},   // amber
    {65, 171, 93},    // green
    {221, 52, 151},   // magenta
    {128, 125, 186},  // purple
    {241, 105, 19},   // orange
    {0, 170, 170},    // teal
    {150, 110, 60},   // brown
}};
constexpr Rgb kUnknownCategory{150, 150, 150};

}  // namespace

Rgb category_color(int index) {
  if (index < 0) return kUnknownCategory;
  return kCategoryPalette[static_cast<size_t>(index) % kCategoryPalette.size()];
}

Rgb class_color(const SemanticMap& map, const std::string& class_name) {
  const ObjectClass* c = map.find_class(class_name);
  return c != nullptr ? c->color : default_class_for(class_name).color;
}

}  // namespace floorcue
