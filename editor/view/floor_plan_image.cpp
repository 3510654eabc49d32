#include "editor/view/floor_plan_image.hpp"

#include <cmath>

namespace floorcue::editor {

QImage floor_plan_image(const OccupancyGrid& grid) {
  QImage image(grid.width_px(), grid.height_px(), QImage::Format_Grayscale8);
  for (int row = 0; row < grid.height_px(); ++row) {
    uchar* line = image.scanLine(row);
    for (int col = 0; col < grid.width_px(); ++col) {
      const int v = grid.value(col, row);
      line[col] = v < 0 ? uchar{205} : static_cast<uchar>(std::lround(255.0 - 2.55 * v));
    }
  }
  return image;
}

}  // namespace floorcue::editor
