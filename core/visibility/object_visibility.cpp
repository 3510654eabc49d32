#include "core/visibility/object_visibility.hpp"

#include <algorithm>

#include "core/visibility/ray_march.hpp"
#include "core/visibility/ray_reach.hpp"
#include "core/visibility/visibility_builder.hpp"

namespace floorcue {

namespace {

constexpr int kBucket_cells = 16;

bool counts(const SemanticMap& map, const Object& o, bool include_dynamic) {
  const ObjectClass* c = map.find_class(o.class_name);
  return include_dynamic || (c != nullptr && !c->dynamic);
}

// Objects by coarse grid bucket, to find those covering a cell quickly.
class ObjectIndex {
 public:
  ObjectIndex(const OccupancyGrid& grid, std::vector<GridBox> boxes)
      : cols_((grid.width_px() + kBucket_cells - 1) / kBucket_cells),
        rows_((grid.height_px() + kBucket_cells - 1) / kBucket_cells),
        boxes_(std::move(boxes)),
        buckets_(static_cast<size_t>(cols_) * static_cast<size_t>(rows_)) {
    for (size_t i = 0; i < boxes_.size(); ++i) {
      const GridBox& b = boxes_[i];
      if (b.empty()) continue;
      for (int r = b.row_min / kBucket_cells; r <= b.row_max / kBucket_cells; ++r) {
        for (int c = b.col_min / kBucket_cells; c <= b.col_max / kBucket_cells; ++c) {
          buckets_[static_cast<size_t>(r) * static_cast<size_t>(cols_) + static_cast<size_t>(c)].push_back(i);
        }
      }
    }
  }
  template <class F>
  void for_each_at(int col, int row, F&& f) const {
    const auto& bucket = buckets_[static_cast<size_t>(row / kBucket_cells) * static_cast<size_t>(cols_) +
                                  static_cast<size_t>(col / kBucket_cells)];
    for (size_t i : bucket) {
      if (boxes_[i].contains(col, row)) f(i);
    }
  }

 private:
  int cols_;
  int rows_;
  std::vector<GridBox> boxes_;
  std::vector<std::vector<size_t>> buckets_;
};

struct Geometry {
  const Level& level;
  VisibilityRaster raster;  // blocked cells only: objects never block
  std::vector<RayDirection> directions;
  double range_cells;
};

Geometry geometry_of(const SemanticMap& map, size_t level_index, const VisibilityConfig& config) {
  validate(config);
  const Level& level = visibility_level(map, level_index);
  const OccupancyGrid& grid = level.floor_plan.grid;
  return {level, VisibilityRaster::build(grid, {}), ray_directions(config.bins),
          config.max_range_m / grid.resolution_m_per_px()};
}

// Whether some free cell sees `box`: first the cells on and around it, then every strip.
bool seen_anywhere(const Geometry& g, const GridBox& box) {
  const VisibilityRaster& r = g.raster;
  for (int row = std::max(0, box.row_min - 1); row <= std::min(r.height - 1, box.row_max + 1); ++row) {
    for (int col = std::max(0, box.col_min - 1); col <= std::min(r.width - 1, box.col_max + 1); ++col) {
      if (r.blocked(col, row)) continue;
      if (box.contains(col, row)) return true;
      for (const RayDirection& d : g.directions) {
        if (ray_reaches_box(r, d, g.range_cells, col, row, box)) return true;
      }
    }
  }
  std::vector<uint32_t> cells;
  for (const RayDirection& d : g.directions) {
    cells_reaching_box(r, d, g.range_cells, box, cells);
    if (!cells.empty()) return true;
  }
  return false;
}

}  // namespace

std::vector<VisibleObject> objects_visible_from(const SemanticMap& map, size_t level_index,
                                                const VisibilityConfig& config, int col, int row,
                                                bool include_dynamic) {
  const Geometry g = geometry_of(map, level_index, config);
  const OccupancyGrid& grid = g.level.floor_plan.grid;
  if (!grid.is_free(col, row)) return {};
  const std::vector<Object>& objects = g.level.objects;
  std::vector<GridBox> boxes;
  for (const Object& o : objects) {
    boxes.push_back(counts(map, o, include_dynamic) ? footprint_cells(grid, o.rect) : GridBox{});
  }
  const ObjectIndex index(grid, boxes);
  std::vector<BinMask> seen(objects.size());
  for (int k = 0; k < config.bins; ++k) {
    auto mark = [&](int c, int r) { index.for_each_at(c, r, [&](size_t i) { seen[i].set(k); }); };
    mark(col, row);
    march_ray(
        g.directions[static_cast<size_t>(k)], g.range_cells, col, row,
        [&](int c, int r) {
          if (!g.raster.contains(c, r)) return RayStep::kStop;
          mark(c, r);
          return g.raster.blocked(c, r) ? RayStep::kStop : RayStep::kContinue;
        },
        [](int, int) -> int64_t { return 0; });
  }
  std::vector<VisibleObject> out;
  for (size_t i = 0; i < objects.size(); ++i) {
    if (seen[i].any()) out.push_back({objects[i].id, objects[i].class_name, seen[i]});
  }
  std::sort(out.begin(), out.end(), [](const VisibleObject& a, const VisibleObject& b) { return a.object_id < b.object_id; });
  return out;
}

std::vector<ObjectReach> object_reach(const SemanticMap& map, size_t level_index, const VisibilityConfig& config) {
  const Geometry g = geometry_of(map, level_index, config);
  const std::vector<Object>& objects = g.level.objects;
  std::vector<ObjectReach> out(objects.size());
  parallel_tasks(static_cast<int>(objects.size()), config.threads, [&](int i) {
    const Object& o = objects[static_cast<size_t>(i)];
    ObjectReach& reach = out[static_cast<size_t>(i)];
    reach.object_id = o.id;
    const GridBox box = footprint_cells(g.level.floor_plan.grid, o.rect);
    std::vector<uint32_t> cells;
    for (const RayDirection& d : g.directions) cells_reaching_box(g.raster, d, g.range_cells, box, cells);
    reach.pairs = static_cast<int>(cells.size());
    std::sort(cells.begin(), cells.end());
    reach.cells = static_cast<int>(std::unique(cells.begin(), cells.end()) - cells.begin());
  });
  return out;
}

std::vector<int> never_visible_objects(const SemanticMap& map, size_t level_index, const VisibilityConfig& config) {
  const Geometry g = geometry_of(map, level_index, config);
  const std::vector<Object>& objects = g.level.objects;
  std::vector<char> never(objects.size(), 0);
  parallel_tasks(static_cast<int>(objects.size()), config.threads, [&](int i) {
    const GridBox box = footprint_cells(g.level.floor_plan.grid, objects[static_cast<size_t>(i)].rect);
    never[static_cast<size_t>(i)] = box.empty() || !seen_anywhere(g, box) ? 1 : 0;
  });
  std::vector<int> ids;
  for (size_t i = 0; i < objects.size(); ++i) {
    if (never[i] != 0) ids.push_back(objects[i].id);
  }
  return ids;
}

}  // namespace floorcue
