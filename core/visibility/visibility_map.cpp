#include "core/visibility/visibility_map.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <iterator>
#include <numbers>

#include "core/common/error.hpp"
#include "core/visibility/content_hash.hpp"
#include "core/visibility/visibility_builder.hpp"

namespace floorcue {

namespace {

constexpr int kMaxGridSide_px = 200000;  // keeps a band's byte offsets within 32 bits

// Little-endian word of `bytes` (1..8) bytes at p; 8 bytes must be readable (band padding).
uint64_t load_word(const uint8_t* p, int bytes) {
  uint64_t w = 0;
  std::memcpy(&w, p, 8);
  if constexpr (std::endian::native == std::endian::big) w = __builtin_bswap64(w);
  return bytes >= 8 ? w : w & ((uint64_t{1} << (8 * bytes)) - 1);
}

// pos mod bins in [0, bins).
double wrap_bins(double pos, int bins) {
  if (std::abs(pos) > 1e12) pos = std::fmod(pos, bins);
  auto whole = static_cast<int64_t>(pos / bins);
  double r = pos - static_cast<double>(whole) * bins;
  if (r < 0) r += bins;
  return r >= bins ? 0.0 : r;
}

// Boxes of footprints in one sorted list but not the other (multiset difference), deduplicated.
std::vector<GridBox> changed_boxes(const std::vector<Footprint>& before,
                                   const std::vector<Footprint>& after) {
  std::vector<Footprint> diff;
  std::set_symmetric_difference(before.begin(), before.end(), after.begin(), after.end(),
                                std::back_inserter(diff));
  std::vector<GridBox> boxes;
  for (const Footprint& f : diff) {
    if (!f.box.empty() && std::find(boxes.begin(), boxes.end(), f.box) == boxes.end()) boxes.push_back(f.box);
  }
  // Two boxes whose bounding box has no more cells than the two together (an object moved by
  // less than its size, or resized) are searched as that one box: every ray that meets either
  // meets it, and recomputing a (cell, bin) pair whose ray meets neither gives what it had, so
  // the result is the same, for about half the search.
  const auto cells = [](const GridBox& b) {
    return int64_t{b.col_max - b.col_min + 1} * int64_t{b.row_max - b.row_min + 1};
  };
  for (bool merged = true; merged;) {
    merged = false;
    for (size_t i = 0; i < boxes.size() && !merged; ++i) {
      for (size_t j = i + 1; j < boxes.size() && !merged; ++j) {
        const GridBox u{
            std::min(boxes[i].col_min, boxes[j].col_min), std::min(boxes[i].row_min, boxes[j].row_min),
            std::max(boxes[i].col_max, boxes[j].col_max), std::max(boxes[i].row_max, boxes[j].row_max)};
        if (cells(u) <= cells(boxes[i]) + cells(boxes[j])) {
          boxes[i] = u;
          boxes.erase(boxes.begin() + static_cast<ptrdiff_t>(j));
          merged = true;
        }
      }
    }
  }
  return boxes;
}

}  // namespace

const Level& visibility_level(const SemanticMap& map, size_t level_index) {
  if (level_index >= map.levels.size()) {
    throw Error("level index " + std::to_string(level_index) + " is out of range: the map has " +
                std::to_string(map.levels.size()) + " level(s)");
  }
  const Level& level = map.levels[level_index];
  if (level.floor_plan.grid.empty()) {
    throw Error("level '" + level.id + "' has no floor plan grid loaded; visibility needs one");
  }
  const OccupancyGrid& g = level.floor_plan.grid;
  if (g.width_px() > kMaxGridSide_px || g.height_px() > kMaxGridSide_px) {
    throw Error("level '" + level.id + "' is too large for a visibility map (at most " +
                std::to_string(kMaxGridSide_px) + " cells a side)");
  }
  return level;
}

void validate(const VisibilityConfig& config) {
  if (config.bins < 1 || config.bins > kMaxVisibilityBins) {
    throw Error("visibility bins must be between 1 and " + std::to_string(kMaxVisibilityBins) + ", got " +
                std::to_string(config.bins));
  }
  if (!std::isfinite(config.max_range_m) || config.max_range_m < 0) {
    throw Error("visibility max_range_m must be a finite number >= 0 (0 = unlimited), got " +
                std::to_string(config.max_range_m));
  }
  if (config.threads < 0)
    throw Error("visibility threads must be >= 0, got " + std::to_string(config.threads));
}

void VisibilityMap::set_inputs(const SemanticMap& map, size_t level_index, const VisibilityConfig& config) {
  validate(config);
  const Level& level = visibility_level(map, level_index);
  const OccupancyGrid& grid = level.floor_plan.grid;
  level_id_ = level.id;
  bins_ = config.bins;
  max_range_m_ = config.max_range_m;
  width_ = grid.width_px();
  height_ = grid.height_px();
  resolution_ = grid.resolution_m_per_px();
  origin_ = grid.origin_m();
  slots_ = ClassSlots::of(map);
  present_bytes_ = std::max(1, (slots_.slots() + 7) / 8);
  mask_bytes_ = (bins_ + 7) / 8;
  grid_hash_ = grid_content_hash(grid);
  classes_hash_ = classes_content_hash(map);
  footprints_ = footprints_of(map, level.objects, grid, slots_);
  objects_hash_ = footprints_content_hash(footprints_);
}

VisibilityMap VisibilityMap::build(const SemanticMap& map, size_t level_index,
                                   const VisibilityConfig& config) {
  VisibilityMap vis;
  vis.set_inputs(map, level_index, config);
  const VisibilityRaster raster =
      VisibilityRaster::build(map.levels[level_index].floor_plan.grid, vis.footprints_);
  VisibilityBuilder::compute_all(vis, raster, config.threads);
  return vis;
}

VisibilityMap::Update VisibilityMap::update(const SemanticMap& map_after, size_t level_index, int threads) {
  const Level& level = visibility_level(map_after, level_index);
  const OccupancyGrid& grid = level.floor_plan.grid;
  const VisibilityConfig config{bins_, max_range_m_, threads};
  if (grid_content_hash(grid) != grid_hash_ || classes_content_hash(map_after) != classes_hash_) {
    *this = build(map_after, level_index, config);
    return Update::kRebuilt;
  }
  level_id_ = level.id;
  std::vector<Footprint> after = footprints_of(map_after, level.objects, grid, slots_);
  if (after == footprints_) return Update::kUnchanged;
  const std::vector<GridBox> boxes = changed_boxes(footprints_, after);
  footprints_ = std::move(after);
  objects_hash_ = footprints_content_hash(footprints_);
  const VisibilityRaster raster = VisibilityRaster::build(grid, footprints_);
  VisibilityBuilder::recompute(*this, raster, boxes, threads);
  return Update::kIncremental;
}

bool VisibilityMap::modelled(int class_index) const {
  return class_index >= 0 && class_index < num_classes() &&
         slots_.slot_of_class[static_cast<size_t>(class_index)] >= 0;
}

const uint8_t* VisibilityMap::record(int col, int row) const {
  const uint32_t o =
      offsets_[static_cast<size_t>(row) * static_cast<size_t>(width_) + static_cast<size_t>(col)];
  return o == kEmptyCell ? nullptr : bands_[static_cast<size_t>(row / kBandRows)].data() + o;
}

BinMask VisibilityMap::mask_at(const uint8_t* rec, uint64_t present, int slot) const {
  const int index = std::popcount(present & ((uint64_t{1} << slot) - 1));
  const uint8_t* p = rec + present_bytes_ + static_cast<ptrdiff_t>(index) * mask_bytes_;
  if (mask_bytes_ <= 8) return {load_word(p, mask_bytes_), 0};
  return {load_word(p, 8), load_word(p + 8, mask_bytes_ - 8)};
}

BinMask VisibilityMap::visible_bins(int col, int row, int class_index) const {
  if (static_cast<unsigned>(col) >= static_cast<unsigned>(width_) ||
      static_cast<unsigned>(row) >= static_cast<unsigned>(height_) ||
      static_cast<unsigned>(class_index) >= slots_.slot_of_class.size()) {
    return {};
  }
  const int slot = slots_.slot_of_class[static_cast<size_t>(class_index)];
  if (slot < 0) return {};
  const uint8_t* rec = record(col, row);
  if (rec == nullptr) return {};
  const uint64_t present = load_word(rec, present_bytes_);
  if (((present >> slot) & 1U) == 0) return {};
  return mask_at(rec, present, slot);
}

bool VisibilityMap::any_visible(int col, int row, int class_index) const {
  return visible_bins(col, row, class_index).any();
}

float VisibilityMap::best_cosine(int col, int row, int class_index, double bearing_rad) const {
  if (!std::isfinite(bearing_rad)) return kNotVisible;
  const BinMask m = visible_bins(col, row, class_index);
  if (!m.any()) return kNotVisible;
  if (bins_ <= 64) return best_cosine_in_word(m.lo, bins_, turn_of(bearing_rad));
  const double position = wrap_bins(bearing_rad * (bins_ / (2 * std::numbers::pi)), bins_);
  return best_cosine_in_mask(m, bins_, position);
}

Eigen::Vector2i VisibilityMap::world_to_cell(const Point2& p) const {
  // Clamped so that absurd coordinates give a cell outside the grid, not an undefined cast.
  auto cell = [](double v) { return static_cast<int>(std::clamp(std::floor(v), -1e9, 1e9)); };
  return {cell((p.x() - origin_.x()) / resolution_), height_ - 1 - cell((p.y() - origin_.y()) / resolution_)};
}

size_t VisibilityMap::memory_bytes() const {
  size_t bytes = offsets_.capacity() * sizeof(uint32_t) + footprints_.capacity() * sizeof(Footprint) +
                 bands_.capacity() * sizeof(std::vector<uint8_t>) +
                 (slots_.slot_of_class.capacity() + slots_.class_of_slot.capacity()) * sizeof(int);
  for (const auto& b : bands_) bytes += b.capacity();
  return bytes;
}

}  // namespace floorcue
