#include "core/map/semantic_map.hpp"

#include <gtest/gtest.h>

namespace floorcue {
namespace {

TEST(DefaultClassFor, PaperClassesKeepTheirTableValues) {
  const ObjectClass door = default_class_for("door");
  EXPECT_EQ(door.name, "door");
  EXPECT_FALSE(door.dynamic);
  // MAPhisto's "people" is the paper's person, a dynamic class (stability below 0.6).
  const ObjectClass people = default_class_for("people");
  EXPECT_EQ(people.name, "people");
  EXPECT_TRUE(people.dynamic);
}

TEST(DefaultClassFor, UnknownClassGetsTheSameColourOnEveryPlatform) {
  // FNV-1a of "robot_arm", spread over [40, 220) per channel; computed by hand in Python:
  //   h = 14695981039346656037; for c in b"robot_arm": h = ((h ^ c) * 1099511628211) % 2**64
  //   (40 + h % 180, 40 + h // 180 % 180, 40 + h // 32400 % 180) == (126, 53, 190)
  const ObjectClass c = default_class_for("robot_arm");
  EXPECT_EQ(c.color.r, 126);
  EXPECT_EQ(c.color.g, 53);
  EXPECT_EQ(c.color.b, 190);
  EXPECT_FALSE(c.confidence_threshold.has_value());  // unknown to the paper: no threshold
  EXPECT_FALSE(c.dynamic);
}

}  // namespace
}  // namespace floorcue
