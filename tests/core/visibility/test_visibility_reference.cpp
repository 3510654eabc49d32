// The fast builder against the plain ray-marching reference (issue: >= 99.5 % agreement of
// (cell, class, bin) entries on JMap and on a generated building).

#include <iostream>

#include <gtest/gtest.h>

#include "core/map/maphisto.hpp"
#include "core/visibility/visibility_map.hpp"
#include "tests/core/visibility/reference_visibility.hpp"
#include "tests/core/visibility/synthetic_building.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue::test {
namespace {

Agreement compare(const VisibilityMap& vis, const ReferenceVisibility& ref, const SemanticMap& map) {
  const OccupancyGrid& g = map.levels[0].floor_plan.grid;
  Agreement a;
  for (int row = 0; row < g.height_px(); ++row) {
    for (int col = 0; col < g.width_px(); ++col) {
      if (!g.is_free(col, row)) continue;
      for (int c = 0; c < static_cast<int>(map.classes.size()); ++c) {
        if (map.classes[static_cast<size_t>(c)].dynamic) continue;
        const BinMask fast = vis.visible_bins(col, row, c);
        const BinMask slow = ref.at(col, row, c);
        a.entries += vis.bins();
        a.visible_in_reference += slow.count();
        a.mismatches += BinMask{fast.lo ^ slow.lo, fast.hi ^ slow.hi}.count();
      }
    }
  }
  return a;
}

void expect_agreement(const SemanticMap& map, const VisibilityConfig& config, const std::string& what) {
  const VisibilityMap vis = VisibilityMap::build(map, 0, config);
  const ReferenceVisibility ref = reference_visibility(map, 0, config.bins, config.max_range_m);
  const Agreement a = compare(vis, ref, map);
  std::cout << what << ": bins " << config.bins << ", range " << config.max_range_m << " m: " << a.mismatches
            << " of " << a.entries << " entries differ (" << a.visible_in_reference << " visible), agreement "
            << a.fraction() * 100 << " %\n";
  EXPECT_GT(a.visible_in_reference, 0);
  EXPECT_GE(a.fraction(), 0.995) << what;
}

TEST(VisibilityReference, GeneratedBuildingAgreesAtDefaultBins) {
  expect_agreement(synthetic_building({.width_px = 320, .height_px = 240, .objects = 80, .seed = 7}), {},
                   "generated building");
}

TEST(VisibilityReference, GeneratedBuildingAgreesWith72BinsAndRange) {
  const SemanticMap map = synthetic_building({.width_px = 300, .height_px = 260, .objects = 70, .seed = 11});
  expect_agreement(map, {.bins = 72, .max_range_m = 3.0}, "generated building");
  expect_agreement(map, {.bins = 128, .max_range_m = 0.0}, "generated building");
}

TEST(VisibilityReference, JMapAgrees) {
  FLOORCUE_REQUIRE_SHARED_DATA("hsmcl-jmap");
  const SemanticMap map = import_maphisto(shared_data_dir() / "hsmcl-jmap").map;
  expect_agreement(map, {}, "JMap");
}

}  // namespace
}  // namespace floorcue::test
