// The cache file: round trip, and stale / truncated / damaged files rejected with a clear
// message (never a crash).

#include <random>

#include <gtest/gtest.h>
#include <zlib.h>

#include "core/common/atomic_write.hpp"
#include "core/common/error.hpp"
#include "core/visibility/visibility_cache.hpp"
#include "tests/core/visibility/synthetic_building.hpp"
#include "tests/core/visibility/visibility_test_util.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue::test {
namespace {

SemanticMap small_map() {
  SemanticMap map = text_map({
      "##############",
      "#......#.....#",
      "#..........?.#",
      "#......#.....#",
      "##############",
  });
  add_object(map, "door", 7, 2, 7, 2);
  add_object(map, "sink", 1, 1, 2, 1);
  add_object(map, "chair", 10, 3, 10, 3);
  return map;
}

std::string error_of(std::string_view bytes) {
  try {
    (void)parse_visibility(bytes, "cache.visibility");
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// Rewrites the trailing CRC so that only the structural checks can catch a change.
void fix_checksum(std::string& bytes) {
  const uLong crc = crc32(crc32(0L, Z_NULL, 0), reinterpret_cast<const Bytef*>(bytes.data()),
                          static_cast<uInt>(bytes.size() - 4));
  for (int i = 0; i < 4; ++i)
    bytes[bytes.size() - 4 + static_cast<size_t>(i)] = static_cast<char>(crc >> (8 * i));
}

TEST(VisibilityCache, RoundTripGivesTheSameMapsAndBytes) {
  const SemanticMap map = synthetic_building({.width_px = 200, .height_px = 160, .objects = 40, .seed = 5});
  const std::vector<VisibilityMap> levels = build_all_levels(map, {.bins = 72, .max_range_m = 4.0});
  const std::string bytes = serialize_visibility(levels);
  const std::vector<VisibilityMap> back = parse_visibility(bytes, "x");
  EXPECT_EQ(back, levels);
  EXPECT_EQ(serialize_visibility(back), bytes);
  TempDir dir;
  save_visibility_cache(dir / "m.visibility", levels);
  EXPECT_EQ(load_visibility_cache(dir / "m.visibility"), levels);
  EXPECT_EQ(check_visibility_cache(dir / "m.visibility", map).status, CacheCheck::Status::kMatch);
}

TEST(VisibilityCache, StaleCacheIsReportedWithTheReason) {
  SemanticMap map = small_map();
  TempDir dir;
  const auto file = dir / "m.visibility";
  save_visibility_cache(file, build_all_levels(map, {}));
  auto check = [&](const SemanticMap& m) { return check_visibility_cache(file, m); };

  SemanticMap moved = map;
  moved.levels[0].objects[1].rect.x_min_m += 0.5;
  moved.levels[0].objects[1].rect.x_max_m += 0.5;
  EXPECT_EQ(check(moved).status, CacheCheck::Status::kStale);
  EXPECT_NE(check(moved).reason.find("objects changed"), std::string::npos) << check(moved).reason;

  SemanticMap wall = map;
  wall.levels[0].floor_plan.grid.set_value(3, 2, 100);
  EXPECT_NE(check(wall).reason.find("floor plan grid changed"), std::string::npos) << check(wall).reason;

  SemanticMap renamed = map;
  renamed.classes[0].name = "basin";
  EXPECT_NE(check(renamed).reason.find("class list changed"), std::string::npos) << check(renamed).reason;

  EXPECT_NE(check_visibility_cache(file, map, VisibilityConfig{.bins = 72}).reason.find("72"),
            std::string::npos);
  EXPECT_EQ(check_visibility_cache(file, map, VisibilityConfig{.bins = 36, .threads = 1}).status,
            CacheCheck::Status::kMatch);
}

TEST(VisibilityCache, ChangesVisibilityIgnoresKeepTheCacheValid) {
  SemanticMap map = small_map();
  TempDir dir;
  const auto file = dir / "m.visibility";
  save_visibility_cache(file, build_all_levels(map, {}));
  map.classes[1].color = {1, 2, 3};               // colours do not matter
  map.classes[1].confidence_threshold = 0.9;      // nor thresholds
  map.levels[0].objects[1].rect.x_max_m -= 0.01;  // nor a move within the same cells
  map.levels[0].objects[2].rect.x_min_m += 0.3;   // nor a dynamic object
  map.levels[0].objects[2].rect.x_max_m += 0.3;
  map.levels[0].floor_plan.grid.set_value(1, 2, 10);                        // a free value that is still free
  for (ObjectClass& c : map.classes) c.lidar_obstacle = !c.lidar_obstacle;  // nor LiDAR obstacles
  EXPECT_EQ(check_visibility_cache(file, map).status, CacheCheck::Status::kMatch)
      << check_visibility_cache(file, map).reason;
}

TEST(VisibilityCache, EveryTruncationIsRejectedAsTruncated) {
  const std::string bytes = serialize_visibility(build_all_levels(small_map(), {}));
  for (size_t n = 0; n < bytes.size(); ++n) {
    const std::string e = error_of(std::string_view(bytes).substr(0, n));
    EXPECT_NE(e.find("cache.visibility: visibility cache truncated"), std::string::npos) << n << ": " << e;
  }
}

TEST(VisibilityCache, EveryFlippedBitIsRejected) {
  const std::string bytes = serialize_visibility(build_all_levels(small_map(), {}));
  for (size_t i = 0; i < bytes.size(); ++i) {
    for (int bit = 0; bit < 8; ++bit) {
      std::string damaged = bytes;
      damaged[i] = static_cast<char>(damaged[i] ^ (1 << bit));
      const std::string e = error_of(damaged);
      const bool clear = e.find("visibility cache corrupt") != std::string::npos ||
                         e.find("visibility cache truncated") != std::string::npos ||
                         e.find("is not a floorcue visibility cache") != std::string::npos;
      EXPECT_TRUE(clear) << "byte " << i << " bit " << bit << ": '" << e << "'";
    }
  }
}

TEST(VisibilityCache, WrongMagicAndOtherVersionsAreNamed) {
  std::string bytes = serialize_visibility(build_all_levels(small_map(), {}));
  std::string other = bytes;
  other[0] = 'X';
  EXPECT_NE(error_of(other).find("is not a floorcue visibility cache"), std::string::npos);
  EXPECT_NE(error_of("").find("truncated"), std::string::npos);
  bytes[8] = 2;  // version
  fix_checksum(bytes);
  EXPECT_NE(error_of(bytes).find("unsupported cache version 2"), std::string::npos) << error_of(bytes);
}

TEST(VisibilityCache, DamageBehindAValidChecksumIsCaughtByTheStructureChecks) {
  const std::string bytes = serialize_visibility(build_all_levels(small_map(), {}));
  std::mt19937_64 rng(99);
  int rejected = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::string damaged = bytes;
    const int flips = 1 + static_cast<int>(rng() % 4);
    for (int f = 0; f < flips; ++f) {
      const size_t at = 20 + rng() % (damaged.size() - 24);  // past the prefix, before the CRC
      damaged[at] = static_cast<char>(rng());
    }
    fix_checksum(damaged);
    try {
      const std::vector<VisibilityMap> levels = parse_visibility(damaged, "x");
      // Accepted only when consistent: then queries must stay in bounds.
      for (const VisibilityMap& v : levels) {
        for (int row = 0; row < v.height_px(); ++row) {
          for (int col = 0; col < v.width_px(); ++col) {
            for (int c = 0; c < v.num_classes(); ++c) (void)v.best_cosine(col, row, c, 1.0);
          }
        }
      }
    } catch (const Error& e) {
      ++rejected;
      EXPECT_NE(std::string(e.what()).find("visibility cache"), std::string::npos) << e.what();
    }
  }
  EXPECT_GT(rejected, 2000);
}

TEST(VisibilityCache, LoadOrBuildReusesAMatchingCacheAndRebuildsOtherwise) {
  SemanticMap map = small_map();
  TempDir dir;
  const auto file = dir / "m.visibility";
  CachedVisibility first = load_or_build_visibility(map, {}, file);
  EXPECT_FALSE(first.from_cache);
  EXPECT_NE(first.rebuilt_because.find("does not exist"), std::string::npos);
  CachedVisibility second = load_or_build_visibility(map, {}, file);
  EXPECT_TRUE(second.from_cache) << second.rebuilt_because;
  EXPECT_EQ(second.levels, first.levels);
  map.levels[0].objects[0].class_name = "plant";
  CachedVisibility third = load_or_build_visibility(map, {}, file);
  EXPECT_FALSE(third.from_cache);
  EXPECT_NE(third.rebuilt_because.find("objects changed"), std::string::npos) << third.rebuilt_because;
  EXPECT_TRUE(load_or_build_visibility(map, {}, file).from_cache);  // rewritten
  write_file_atomic(file, "garbage");
  CachedVisibility fourth = load_or_build_visibility(map, {}, file);
  EXPECT_FALSE(fourth.from_cache);
  EXPECT_NE(fourth.rebuilt_because.find("is not a floorcue visibility cache"), std::string::npos);
}

TEST(VisibilityCache, MissingFileIsAnIoError) {
  TempDir dir;
  EXPECT_THROW((void)check_visibility_cache(dir / "absent.visibility", small_map()), Error);
}

TEST(VisibilityCache, DefaultPathSitsBesideTheMap) {
  EXPECT_EQ(default_visibility_cache_path("maps/office.floorcue.json"),
            std::filesystem::path("maps/office.visibility"));
  EXPECT_EQ(default_visibility_cache_path("a/floor.config"), std::filesystem::path("a/floor.visibility"));
  TempDir dir;
  EXPECT_EQ(default_visibility_cache_path(dir.path()), dir.path() / "floor.visibility");
}

}  // namespace
}  // namespace floorcue::test
