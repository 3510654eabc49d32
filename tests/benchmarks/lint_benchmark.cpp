// Prints how long `floorcue lint` takes (issue: JMap < 1 s; a 4000 x 4000-cell level with
// 2,000 objects and 300 rooms < 10 s). Not a test: run by hand from the project root,
//   build/tests/benchmarks/lint_benchmark [path/to/hsmcl-jmap]   (default ../shared/data/hsmcl-jmap)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "core/common/error.hpp"
#include "core/lint/lint.hpp"
#include "core/map/maphisto.hpp"

namespace {

using floorcue::Level;
using floorcue::LintConfig;
using floorcue::OccupancyGrid;
using floorcue::Point2;
using floorcue::SemanticMap;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// 300 rooms of 200 x 266 cells (10 m x 13.3 m) in a 20 x 15 grid; 2-cell walls with a 1 m
// door in each room's west and south walls (the outer wall stays closed), so that most rooms
// are congruent: the ambiguity rule's worst case. 2,000 objects of random static classes at
// random places inside the rooms (seeded: the same level every run).
SemanticMap generated_level() {
  constexpr int kSize = 4000;
  constexpr int kCols = 20;
  constexpr int kRows = 15;
  constexpr int kW = kSize / kCols;
  constexpr int kH = kSize / kRows;
  SemanticMap map;
  map.classes = floorcue::default_classes();
  map.categories = floorcue::default_categories();
  Level level;
  level.id = "0";
  OccupancyGrid g(kSize, kSize, 0.05, Point2::Zero(), 0);
  auto fill = [&](int c0, int r0, int c1, int r1, int8_t v) {
    for (int r = std::max(r0, 0); r <= std::min(r1, kSize - 1); ++r)
      for (int c = std::max(c0, 0); c <= std::min(c1, kSize - 1); ++c) g.set_value(c, r, v);
  };
  fill(0, 0, kSize - 1, 1, 100);
  fill(0, kSize - 2, kSize - 1, kSize - 1, 100);
  fill(0, 0, 1, kSize - 1, 100);
  fill(kSize - 2, 0, kSize - 1, kSize - 1, 100);
  int id = 1;
  for (int i = 0; i < kCols; ++i) {
    for (int j = 0; j < kRows; ++j) {
      const int c0 = i * kW;
      const int r0 = j * kH;
      fill(c0 + kW - 1, r0, c0 + kW, r0 + kH, 100);  // east wall
      fill(c0, r0 + kH - 1, c0 + kW, r0 + kH, 100);  // south wall
      if (i + 1 < kCols) fill(c0 + kW - 1, r0 + 100, c0 + kW, r0 + 119, 0);
      if (j + 1 < kRows) fill(c0 + 90, r0 + kH - 1, c0 + 109, r0 + kH, 0);
      const Point2 a = g.corner(c0 + 1, r0 + kH - 1);
      const Point2 b = g.corner(c0 + kW - 1, r0 + 1);
      level.rooms.push_back(
          {id, "room " + std::to_string(id), "office", {a, {b.x(), a.y()}, b, {a.x(), b.y()}}});
      ++id;
    }
  }
  std::mt19937 rng(42);
  const std::vector<std::string> classes = {"sink",    "door", "oven",    "whiteboard",   "table", "plant",
                                            "drawers", "sofa", "storage", "extinguisher", "desk"};
  std::uniform_int_distribution<size_t> pick_class(0, classes.size() - 1);
  std::uniform_int_distribution<int> pick_room(0, kCols * kRows - 1);
  std::uniform_real_distribution<double> u(0.1, 0.9);
  std::uniform_real_distribution<double> size(0.3, 1.5);
  for (int k = 0; k < 2000; ++k) {
    const floorcue::Room& room = level.rooms[static_cast<size_t>(pick_room(rng))];
    const floorcue::Rect box = floorcue::bounding_box(room.region);
    const double x = box.x_min_m + u(rng) * box.width_m();
    const double y = box.y_min_m + u(rng) * box.height_m();
    const double w = size(rng);
    const double h = size(rng);
    level.objects.push_back({1000 + k,
                             classes[pick_class(rng)],
                             {x, y, std::min(x + w, box.x_max_m), std::min(y + h, box.y_max_m)}});
  }
  level.floor_plan.grid = std::move(g);
  map.levels.push_back(std::move(level));
  return map;
}

void time_lint(const char* what, const SemanticMap& map, const floorcue::LintInputs& inputs) {
  LintConfig config;
  auto t0 = std::chrono::steady_clock::now();
  const auto report = floorcue::lint_map(map, config, inputs);
  const double all_s = seconds_since(t0);
  config.rule_levels["FC601"] = floorcue::RuleLevel::kOff;
  t0 = std::chrono::steady_clock::now();
  (void)floorcue::lint_map(map, config, inputs);
  const double without_s = seconds_since(t0);
  std::printf("%s: lint %.3f s (%zu findings); without FC601 ambiguity %.3f s\n", what, all_s,
              report.findings.size(), without_s);
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path jmap = argc > 1
                                         ? std::filesystem::path(argv[1])
                                         : std::filesystem::path(FLOORCUE_SHARED_DATA_DIR) / "hsmcl-jmap";
  try {
    if (std::filesystem::is_directory(jmap)) {
      const auto t0 = std::chrono::steady_clock::now();
      floorcue::MaphistoImport imported = floorcue::import_maphisto(jmap);
      std::printf("JMap: import %.3f s\n", seconds_since(t0));
      floorcue::LintInputs inputs;
      inputs.native = false;
      inputs.import_warnings = imported.warnings;
      time_lint("JMap (521 x 551 cells, 19 rooms, 153 MAPhisto objects)", imported.map, inputs);
    } else {
      std::printf("JMap: %s not found, skipped\n", jmap.string().c_str());
    }
    const auto t0 = std::chrono::steady_clock::now();
    const SemanticMap big = generated_level();
    std::printf("generated level: built in %.3f s\n", seconds_since(t0));
    time_lint("generated 4000 x 4000 cells, 300 rooms, 2000 objects", big, {});
  } catch (const floorcue::Error& e) {
    std::fprintf(stderr, "lint_benchmark: %s\n", e.what());
    return 2;
  }
  return 0;
}
