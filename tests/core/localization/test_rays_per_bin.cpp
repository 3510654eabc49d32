// The localizer's bins from a visibility map with several rays per bin (localization_map.hpp).
#include <gtest/gtest.h>

#include "core/common/error.hpp"
#include "core/localization/localization_map.hpp"
#include "core/visibility/visibility_map.hpp"
#include "tests/core/localization/synthetic_world.hpp"

namespace floorcue {
namespace {

TEST(RaysPerBin, ABinIsVisibleWhenAnyOfItsRaysSeesTheClass) {
  const SemanticMap map = test::make_office_map(0.1);
  const VisibilityMap one = VisibilityMap::build(map, 0, {.bins = 36});
  const VisibilityMap three = VisibilityMap::build(map, 0, {.bins = 108});
  const BearingMasks paper = bearing_masks_from(one, map.classes.size());
  const BearingMasks sectors = bearing_masks_from(three, map.classes.size(), 3);
  ASSERT_EQ(sectors.bins(), 36);
  const int extinguisher = map.class_index("extinguisher");
  int gained = 0;
  for (int row = 0; row < one.height_px(); ++row) {
    for (int col = 0; col < one.width_px(); ++col) {
      for (int c = 0; c < static_cast<int>(map.classes.size()); ++c) {
        const uint64_t a = paper.mask(col, row, c);
        const uint64_t b = sectors.mask(col, row, c);
        // Bin k's middle ray is the 36-bin ray k, so nothing the paper's map sees is lost...
        ASSERT_EQ(a & ~b, 0U) << col << "," << row << " class " << c;
        // ... and bin k is exactly the OR of rays 3k-1, 3k, 3k+1.
        uint64_t expected = 0;
        for (int k = 0; k < 36; ++k) {
          for (int j = -1; j <= 1; ++j) {
            if (three.visible_bins(col, row, c).test((3 * k + j + 108) % 108)) expected |= uint64_t{1} << k;
          }
        }
        ASSERT_EQ(b, three.any_visible(col, row, c) ? expected : 0U) << col << "," << row << " class " << c;
        if (c == extinguisher && a == 0 && b != 0) ++gained;
      }
    }
  }
  // The 0.2 m extinguisher slips between 10-degree rays from many cells that see it.
  EXPECT_GT(gained, 50);
}

TEST(RaysPerBin, BinsThatAreNotAMultipleAreAnError) {
  const SemanticMap map = test::make_office_map(0.2);
  const VisibilityMap vis = VisibilityMap::build(map, 0, {.bins = 40});
  EXPECT_THROW((void)bearing_masks_from(vis, map.classes.size(), 3), Error);
  EXPECT_EQ(bearing_masks_from(vis, map.classes.size(), 5).bins(), 8);
}

}  // namespace
}  // namespace floorcue
