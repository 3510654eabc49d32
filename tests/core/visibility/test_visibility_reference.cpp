// The fast builder against the plain ray-marching reference: every (cell, class, bin) entry
// agrees, class by class, on JMap and on generated buildings (docs/visibility.md).

#include <iostream>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "core/map/maphisto.hpp"
#include "core/visibility/visibility_map.hpp"
#include "tests/core/visibility/reference_visibility.hpp"
#include "tests/core/visibility/synthetic_building.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue::test {
namespace {

// Agreement of the (free cell, bin) entries of each modelled class (empty for dynamic ones).
std::vector<Agreement> compare(const VisibilityMap& vis, const ReferenceVisibility& ref,
                               const SemanticMap& map) {
  const OccupancyGrid& g = map.levels[0].floor_plan.grid;
  std::vector<Agreement> per_class(map.classes.size());
  for (int row = 0; row < g.height_px(); ++row) {
    for (int col = 0; col < g.width_px(); ++col) {
      if (!g.is_free(col, row)) continue;
      for (int c = 0; c < static_cast<int>(map.classes.size()); ++c) {
        if (map.classes[static_cast<size_t>(c)].dynamic) continue;
        const BinMask fast = vis.visible_bins(col, row, c);
        const BinMask slow = ref.at(col, row, c);
        Agreement& a = per_class[static_cast<size_t>(c)];
        a.entries += vis.bins();
        a.visible_in_reference += slow.count();
        a.mismatches += BinMask{fast.lo ^ slow.lo, fast.hi ^ slow.hi}.count();
      }
    }
  }
  return per_class;
}

// docs/visibility.md: the builder and the reference agree on every entry, class by class. Every
// class with an object in the level must be seen from somewhere, so that a class the builder
// (or the reference) dropped cannot pass as "nothing to disagree about".
void expect_agreement(const SemanticMap& map, const VisibilityConfig& config, const std::string& what) {
  const VisibilityMap vis = VisibilityMap::build(map, 0, config);
  const ReferenceVisibility ref = reference_visibility(map, 0, config.bins, config.max_range_m);
  const std::vector<Agreement> per_class = compare(vis, ref, map);
  std::set<std::string> placed;
  for (const Object& o : map.levels[0].objects) placed.insert(o.class_name);
  int64_t mismatches = 0;
  int64_t entries = 0;
  for (size_t c = 0; c < per_class.size(); ++c) {
    const ObjectClass& cls = map.classes[c];
    const Agreement& a = per_class[c];
    mismatches += a.mismatches;
    entries += a.entries;
    if (cls.dynamic) continue;
    if (placed.contains(cls.name)) {
      EXPECT_GT(a.visible_in_reference, 0) << what << ", class " << cls.name;
    }
    EXPECT_EQ(a.mismatches, 0) << what << ", class " << cls.name << ": " << a.mismatches << " of "
                               << a.entries << " entries differ (" << a.visible_in_reference
                               << " visible in the reference)";
  }
  std::cout << what << ": bins " << config.bins << ", range " << config.max_range_m << " m: " << mismatches
            << " of " << entries << " entries differ\n";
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

// More than 15 modelled classes with objects: the builder's rays read the raster's 64-bit labels
// instead of its 16-bit copy (core/visibility/ray_march.hpp, BorderedRaster).
TEST(VisibilityReference, GeneratedBuildingWithTwentyClassesAgrees) {
  SemanticMap map = synthetic_building({.width_px = 240, .height_px = 200, .objects = 90, .seed = 5});
  const ObjectClass base = map.classes[static_cast<size_t>(map.class_index("table"))];
  int extra = 0;
  for (size_t i = 0; i < map.levels[0].objects.size(); i += 3) {
    ObjectClass c = base;
    c.name = "extra-" + std::to_string(extra++ % 20);
    if (map.class_index(c.name) < 0) map.classes.push_back(c);
    map.levels[0].objects[i].class_name = c.name;
  }
  int modelled = 0;
  for (const ObjectClass& c : map.classes) modelled += c.dynamic ? 0 : 1;
  ASSERT_GE(modelled, 30);
  expect_agreement(map, {}, "generated building, 20 more classes");
}

TEST(VisibilityReference, JMapAgrees) {
  FLOORCUE_REQUIRE_SHARED_DATA("hsmcl-jmap");
  const SemanticMap map = import_maphisto(shared_data_dir() / "hsmcl-jmap").map;
  expect_agreement(map, {}, "JMap");
}

}  // namespace
}  // namespace floorcue::test
