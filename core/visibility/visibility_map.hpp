#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/map/semantic_map.hpp"
#include "core/visibility/bin_mask.hpp"
#include "core/visibility/visibility_raster.hpp"

namespace floorcue {

// Parameters of a visibility map (paper Sec. III-D). docs/visibility.md explains the model.
struct VisibilityConfig {
  // Bearing bins per cell; bin k points at world angle 2 pi k / bins. The paper's code uses 36
  // (10 degrees). 1..kMaxVisibilityBins.
  int bins = 36;
  // Rays see no farther than this (metres, from the cell centre); 0 = unlimited, as in the paper.
  double max_range_m = 0.0;
  // Builder threads; 0 = std::thread::hardware_concurrency(). The result does not depend on it.
  int threads = 0;
};

// Throws floorcue::Error when a field is out of range.
void validate(const VisibilityConfig& config);

// Level `level_index` of `map`, checked as VisibilityMap::build checks it: it exists, has a
// floor plan grid and is not too large (floorcue::Error otherwise).
[[nodiscard]] const Level& visibility_level(const SemanticMap& map, size_t level_index);

// For every free cell of one level and every modelled class, the set of bearing bins in which
// an object of that class is visible (paper Sec. III-D): a ray from the cell centre reaches the
// object's cells without crossing an occupied or unknown cell. Classes marked dynamic are not
// modelled (Sec. III-E): they are never visible here. Compact (per cell: an offset, then only
// the classes it sees) and exact: docs/visibility.md.
class VisibilityMap {
 public:
  static constexpr float kNotVisible = -2.0f;
  static constexpr int kBandRows = 16;  // storage is split into bands of rows

  // class_index = index into SemanticMap::classes; bin k points at world angle 2*pi*k/bins.
  // Throws floorcue::Error for a bad config, a missing level or a level without a grid.
  static VisibilityMap build(const SemanticMap& map, size_t level_index, const VisibilityConfig& config);

  [[nodiscard]] int bins() const { return bins_; }
  [[nodiscard]] int width_px() const { return width_; }
  [[nodiscard]] int height_px() const { return height_; }
  [[nodiscard]] int num_classes() const { return static_cast<int>(slots_.slot_of_class.size()); }
  [[nodiscard]] double max_range_m() const { return max_range_m_; }
  [[nodiscard]] double resolution_m_per_px() const { return resolution_; }
  [[nodiscard]] const Eigen::Vector2d& origin_m() const { return origin_; }
  [[nodiscard]] const std::string& level_id() const { return level_id_; }
  [[nodiscard]] const ClassSlots& slots() const { return slots_; }
  // False for dynamic classes and indices out of range.
  [[nodiscard]] bool modelled(int class_index) const;

  // false outside the grid / non-free cell / class not modelled.
  [[nodiscard]] bool any_visible(int col, int row, int class_index) const;
  // Paper Eq. (4) inner term: max over visible bins b of cos(angle(b) - bearing_rad); O(1), no
  // allocation. kNotVisible when the class has no visible bin at this cell (or the cell is
  // outside / not free, or bearing_rad is not finite).
  [[nodiscard]] float best_cosine(int col, int row, int class_index, double bearing_rad) const;
  // The visible bins (empty in the same cases as any_visible).
  [[nodiscard]] BinMask visible_bins(int col, int row, int class_index) const;
  // Cell of a world point (map_server convention, OccupancyGrid::world_to_cell).
  [[nodiscard]] Eigen::Vector2i world_to_cell(const Point2& p) const;

  // What this map was computed from, to tell whether it still fits a map (see
  // visibility_cache.hpp): the grid's size, frame and cell states; the class list; the
  // footprints of the modelled objects.
  [[nodiscard]] uint64_t grid_hash() const { return grid_hash_; }
  [[nodiscard]] uint64_t classes_hash() const { return classes_hash_; }
  [[nodiscard]] uint64_t objects_hash() const { return objects_hash_; }
  [[nodiscard]] const std::vector<Footprint>& footprints() const { return footprints_; }

  // Brings the map up to date with level `level_index` of `map_after`. When only objects
  // changed (added, moved, resized, deleted, class changed: any number of them), only the
  // (cell, bin) pairs whose ray meets a footprint that changed are recomputed, and the result
  // is identical to build(map_after, ...). Otherwise (grid or class list changed) it rebuilds.
  enum class Update { kUnchanged, kIncremental, kRebuilt };
  // `threads` as in VisibilityConfig.
  Update update(const SemanticMap& map_after, size_t level_index, int threads = 0);

  // Bytes held (offsets, record bands, footprints), not counting the object itself.
  [[nodiscard]] size_t memory_bytes() const;
  friend bool operator==(const VisibilityMap&, const VisibilityMap&) = default;

  // The stored form, for the cache file. Per cell (row-major) `offsets` holds kEmptyCell or
  // the byte offset of its record in band row / kBandRows. A record is present_bytes() bytes
  // of little-endian slot bits, then for each set slot in increasing order mask_bytes() bytes
  // of little-endian bin bits. Bands carry kBandPadding zero bytes after their records.
  static constexpr uint32_t kEmptyCell = 0xFFFFFFFFU;
  static constexpr size_t kBandPadding = 16;
  struct Layout {
    std::string level_id;
    int bins = 0;
    double max_range_m = 0.0;
    int width = 0;
    int height = 0;
    double resolution = 0.0;
    Eigen::Vector2d origin = Eigen::Vector2d::Zero();
    ClassSlots slots;
    uint64_t grid_hash = 0;
    uint64_t classes_hash = 0;
    uint64_t objects_hash = 0;
    std::vector<Footprint> footprints;
    std::vector<uint32_t> offsets;
    std::vector<std::vector<uint8_t>> bands;  // without the padding
  };
  [[nodiscard]] Layout layout() const;
  // Checks every size, offset and bit against the rest (floorcue::Error "corrupt: ..." naming
  // what is wrong), so a damaged file cannot make a query read out of bounds.
  [[nodiscard]] static VisibilityMap from_layout(Layout layout);

  [[nodiscard]] int present_bytes() const { return present_bytes_; }
  [[nodiscard]] int mask_bytes() const { return mask_bytes_; }

 private:
  // Record of cell (col, row), or nullptr when it sees no modelled class.
  [[nodiscard]] const uint8_t* record(int col, int row) const;
  [[nodiscard]] BinMask mask_at(const uint8_t* record, uint64_t present, int slot) const;
  void set_inputs(const SemanticMap& map, size_t level_index, const VisibilityConfig& config);
  friend class VisibilityBuilder;

  std::string level_id_;
  int bins_ = 0;
  double max_range_m_ = 0.0;
  int width_ = 0;
  int height_ = 0;
  double resolution_ = 0.0;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  ClassSlots slots_;
  int present_bytes_ = 1;
  int mask_bytes_ = 1;
  uint64_t grid_hash_ = 0;
  uint64_t classes_hash_ = 0;
  uint64_t objects_hash_ = 0;
  std::vector<Footprint> footprints_;
  std::vector<uint32_t> offsets_;
  std::vector<std::vector<uint8_t>> bands_;
};

}  // namespace floorcue
