#pragma once

#include <gtest/gtest.h>

#include "core/map/semantic_map.hpp"

namespace floorcue::test {

// `a` and `b` agree on everything a MAPhisto folder holds (maphisto.hpp): classes, categories,
// level id, floor plan parameters and cells, rooms (id, name, category, region) and objects
// (id, class, rectangle), all exactly. Not compared: map name, image path, level name, metadata.
inline void expect_same_in_maphisto(const SemanticMap& a, const SemanticMap& b) {
  EXPECT_EQ(a.classes, b.classes);
  EXPECT_EQ(a.categories, b.categories);
  ASSERT_EQ(a.levels.size(), b.levels.size());
  for (size_t i = 0; i < a.levels.size(); ++i) {
    const Level& la = a.levels[i];
    const Level& lb = b.levels[i];
    EXPECT_EQ(la.id, lb.id);
    MapServerParams pa = la.floor_plan.params;
    MapServerParams pb = lb.floor_plan.params;
    pa.image = pb.image = "";
    EXPECT_EQ(pa, pb);
    EXPECT_EQ(la.floor_plan.grid.values(), lb.floor_plan.grid.values());
    ASSERT_EQ(la.rooms.size(), lb.rooms.size());
    for (size_t r = 0; r < la.rooms.size(); ++r)
      EXPECT_EQ(la.rooms[r], lb.rooms[r]) << "room " << la.rooms[r].id;
    ASSERT_EQ(la.objects.size(), lb.objects.size());
    for (size_t o = 0; o < la.objects.size(); ++o) {
      EXPECT_EQ(la.objects[o], lb.objects[o]) << "object " << la.objects[o].id;
    }
  }
}

}  // namespace floorcue::test
