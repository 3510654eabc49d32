// FC601 on twin offices that only differ behind their walls (issue 18, part 2): a row of
// offices above a corridor, the outermost one with the building's thick outer wall on its
// left, the others with thin interior walls. A LiDAR sees only the inner face of a wall, so
// two offices with the same free space and the same furniture at the same offsets are
// indistinguishable whatever is on the other side of their walls.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/cad/cad_import.hpp"
#include "core/lint/lint_rule.hpp"
#include "core/map/maphisto.hpp"
#include "tests/core/lint/lint_test_maps.hpp"
#include "tests/support/test_support.hpp"

namespace floorcue::test {
namespace {

namespace fs = std::filesystem;

// Cells of the building (0.05 m): outer walls 6 cells (0.3 m), interior walls 2 cells (0.1 m).
// Four offices of 70 x 80 free cells (3.5 m x 4 m) side by side: office k's free space is
// columns kFirst[k]..kFirst[k] + 69, rows 6..85; a corridor (rows 88..127) below them. Each
// office has a 0.9 m door gap in the wall below it (rows 86..87) at columns 10..27 of the
// office. Room regions are drawn as a roomseg image would have them: each office reaches to
// the middle of its interior walls and over its outer walls, the corridor takes the rest.
constexpr int kFirst[] = {6, 78, 150, 222};
constexpr int kOfficeW = 70;
constexpr int kWidth = 298;
constexpr int kHeight = 134;

// Furniture at offsets (columns, rows) from the office's top-left free cell, inclusive.
struct Placed {
  const char* class_name;
  int c0, r0, c1, r1;
};
// The twins' furniture: the desk and the drawers against the right wall, the storage along
// the top wall, the whiteboard on the left wall.
constexpr Placed kTwinFurniture[] = {
    {"desk", 40, 10, 69, 25},
    {"drawers", 60, 27, 69, 36},
    {"storage", 0, 0, 39, 7},
    {"whiteboard", 0, 30, 1, 59},
};

class TwinOffices {
 public:
  TwinOffices() {
    map_.name = "twin-offices";
    map_.classes = default_classes();
    map_.categories = default_categories();
    Level level;
    level.id = "0";
    level.floor_plan.image = "twin-offices.png";
    level.floor_plan.params.resolution_m_per_px = kRes;
    OccupancyGrid g(kWidth, kHeight, kRes, Point2::Zero(), 100);
    fill_cells(g, 6, 88, kWidth - 7, 127, 0);  // corridor
    for (int k = 0; k < 4; ++k) {
      const int c = kFirst[k];
      fill_cells(g, c, 6, c + kOfficeW - 1, 85, 0);
      fill_cells(g, c + 10, 86, c + 27, 87, 0);  // door gap
      const int left = k == 0 ? 0 : c - 1;
      const int right = k == 3 ? kWidth - 1 : c + kOfficeW;
      level.rooms.push_back(
          {k + 1, "Office " + std::to_string(101 + k), "office", cell_polygon(g, left, 0, right, 86)});
      // The door rectangle reaches one row into the office and into the corridor, so the
      // MAPhisto export lists it in both rooms and the import merges it again.
      level.objects.push_back({10 * (k + 1), "door", cell_rect(g, c + 10, 85, c + 27, 88)});
    }
    level.rooms.push_back({5, "Corridor", "corridor", cell_polygon(g, 0, 87, kWidth - 1, kHeight - 1)});
    level.floor_plan.grid = std::move(g);
    map_.levels.push_back(std::move(level));
    // Offices 101 and 103 are the twins: 101 has the thick outer wall on its left, 103 the thin
    // wall to office 102.
    furnish(0, kTwinFurniture);
    furnish(2, kTwinFurniture);
    // Office 102: drawers against its right wall (the thin wall to office 103) and a table.
    add(1, {"drawers", 60, 50, 69, 59});
    add(1, {"table", 20, 30, 45, 45});
    // Office 104: a sink and a plant, away from its walls.
    add(3, {"sink", 30, 40, 40, 50});
    add(3, {"plant", 10, 60, 15, 65});
  }

  [[nodiscard]] SemanticMap& map() { return map_; }
  [[nodiscard]] Object& object(int id) {
    for (Object& o : map_.levels[0].objects) {
      if (o.id == id) return o;
    }
    throw std::out_of_range("no object " + std::to_string(id));
  }
  // The id of the object added for the twins' furniture entry `i` in office `k`.
  [[nodiscard]] static int furniture_id(int k, int i) { return 10 * (k + 1) + 1 + i; }

  [[nodiscard]] Rect cells(int k, const Placed& p) const {
    const int c = kFirst[k];
    return cell_rect(map_.levels[0].floor_plan.grid, c + p.c0, 6 + p.r0, c + p.c1, 6 + p.r1);
  }

 private:
  template <size_t N>
  void furnish(int k, const Placed (&items)[N]) {
    for (size_t i = 0; i < N; ++i) {
      map_.levels[0].objects.push_back(
          {furniture_id(k, static_cast<int>(i)), items[i].class_name, cells(k, items[i])});
    }
  }
  void add(int k, const Placed& p) {
    map_.levels[0].objects.push_back({next_id_++, p.class_name, cells(k, p)});
  }

  SemanticMap map_;
  int next_id_ = 100;
};

// The rooms an FC601 finding names, by id.
std::vector<int> named_rooms(const Diagnostic& d, const SemanticMap& map) {
  std::vector<int> ids;
  for (const Room& r : map.levels[0].rooms) {
    if (d.message.find("room " + std::to_string(r.id) + " (") != std::string::npos) ids.push_back(r.id);
  }
  return ids;
}

LintConfig generous() {
  LintConfig c;
  c.ambiguity.geometry_tolerance_m = 1.0;
  c.ambiguity.semantic_tolerance_m = 3.0;
  return c;
}

// The map as a native file and as a MAPhisto folder, linted from disk as `floorcue lint` does.
struct OnDisk {
  TempDir dir;
  fs::path native;
  fs::path maphisto;
  explicit OnDisk(SemanticMap map) {
    native = dir / "twin-offices.floorcue.json";
    save_map_and_floor_plans(map, native);
    maphisto = dir / "twin-offices-maphisto";
    (void)export_maphisto(map, 0, maphisto);
    // As in the JMap's folder, an object listed in two rooms has a different id in each (the
    // export writes the same id), so the import merges them with a warning.
    nlohmann::json config = nlohmann::json::parse(read_text(maphisto / "floor.config"));
    std::set<int> seen;
    for (auto& room : config.at("rooms")) {
      for (auto& object : room.at("objects")) {
        const int id = object.at("id").get<int>();
        if (!seen.insert(id).second) object["id"] = id + 1000;
      }
    }
    write_text(maphisto / "floor.config", config.dump(2));
  }
};

TEST(LintRuleFC601, TwinOfficesBehindAThickAndAThinWallAreAmbiguous) {
  TwinOffices building;
  const SemanticMap& map = building.map();
  for (const LintConfig& config : {LintConfig{}, generous()}) {
    const auto found = findings_of(lint(map, config), rule::kAmbiguousRooms);
    ASSERT_EQ(found.size(), 1U) << "tolerances " << config.ambiguity.geometry_tolerance_m << " / "
                                << config.ambiguity.semantic_tolerance_m;
    EXPECT_EQ(named_rooms(found[0], map), (std::vector<int>{1, 3})) << found[0].message;
    EXPECT_NE(found[0].message.find("1 desk, 1 door, 1 drawers, 1 storage, 1 whiteboard"), std::string::npos)
        << found[0].message;
  }
}

TEST(LintRuleFC601, TwinOfficesAreAmbiguousInTheNativeFileAndInTheMaphistoFolder) {
  TwinOffices building;
  OnDisk disk(building.map());
  for (const fs::path& path : {disk.native, disk.maphisto}) {
    const LintReport report = lint_path(path, {});
    const auto found = findings_of(report, rule::kAmbiguousRooms);
    ASSERT_EQ(found.size(), 1U) << path;
    EXPECT_NE(found[0].message.find("room 1 (Office 101) and room 3 (Office 103) look the same"),
              std::string::npos)
        << path << ": " << found[0].message;
  }
  // The folder lists each door in its office and in the corridor; the import merged them.
  const LintReport folder = lint_path(disk.maphisto, {});
  int merged = 0;
  for (const Diagnostic& d : findings_of(folder, rule::kImportWarning)) {
    if (d.message.find("merged into one object") != std::string::npos) ++merged;
  }
  EXPECT_EQ(merged, 4) << "expected the four doors listed twice";
}

TEST(LintRuleFC601, MovingTheWhiteboardOfOneTwinToAnotherWallBreaksTheTie) {
  TwinOffices building;
  // Office 103's whiteboard from its left wall to its right wall, below the drawers.
  building.object(TwinOffices::furniture_id(2, 3)).rect = building.cells(2, {"whiteboard", 68, 45, 69, 74});
  EXPECT_TRUE(findings_of(lint(building.map()), rule::kAmbiguousRooms).empty());
  OnDisk disk(building.map());
  EXPECT_TRUE(findings_of(lint_path(disk.native, {}), rule::kAmbiguousRooms).empty());
  EXPECT_TRUE(findings_of(lint_path(disk.maphisto, {}), rule::kAmbiguousRooms).empty());
}

}  // namespace
}  // namespace floorcue::test
