// VisibilityMap <-> its stored form (VisibilityMap::Layout), with every invariant a query relies
// on checked when reading, so that a damaged cache cannot cause an out-of-bounds read.

#include <algorithm>
#include <bit>
#include <cmath>

#include "core/common/error.hpp"
#include "core/common/little_endian.hpp"
#include "core/visibility/visibility_map.hpp"

namespace floorcue {

namespace {

[[noreturn]] void corrupt(const std::string& what) { throw Error("corrupt: " + what); }

void check_slots(const ClassSlots& s) {
  if (s.slots() > ClassSlots::kMaxSlots) corrupt("more than 63 modelled classes");
  int next = 0;
  for (size_t c = 0; c < s.slot_of_class.size(); ++c) {
    const int slot = s.slot_of_class[c];
    if (slot == -1) continue;
    if (slot != next || static_cast<size_t>(slot) >= s.class_of_slot.size() ||
        s.class_of_slot[static_cast<size_t>(slot)] != static_cast<int>(c)) {
      corrupt("class slot table is inconsistent at class " + std::to_string(c));
    }
    ++next;
  }
  if (next != s.slots()) corrupt("class slot table is inconsistent");
}

void check_footprints(const VisibilityMap::Layout& l) {
  for (const Footprint& f : l.footprints) {
    const GridBox& b = f.box;
    if (f.slot < 0 || f.slot >= l.slots.slots() || b.empty() || b.col_min < 0 || b.row_min < 0 ||
        b.col_max >= l.width || b.row_max >= l.height) {
      corrupt("an object footprint lies outside the grid or has an unknown class slot");
    }
  }
  if (!std::is_sorted(l.footprints.begin(), l.footprints.end())) corrupt("object footprints are not sorted");
}

// Records of one band must be packed in cell order, each well formed.
void check_band(const VisibilityMap::Layout& l, size_t band, int present_bytes, int mask_bytes) {
  const std::vector<uint8_t>& blob = l.bands[band];
  const uint64_t slot_bits = (uint64_t{1} << l.slots.slots()) - 1;  // at most 63 slots
  auto low_bits = [](int n) { return n >= 64 ? ~uint64_t{0} : n <= 0 ? 0 : (uint64_t{1} << n) - 1; };
  const uint64_t valid_lo = low_bits(l.bins);
  const uint64_t valid_hi = low_bits(l.bins - 64);
  const int first = static_cast<int>(band) * VisibilityMap::kBandRows;
  const int end = std::min(l.height, first + VisibilityMap::kBandRows);
  size_t pos = 0;
  for (size_t i = static_cast<size_t>(first) * static_cast<size_t>(l.width);
       i < static_cast<size_t>(end) * static_cast<size_t>(l.width); ++i) {
    const uint32_t o = l.offsets[i];
    if (o == VisibilityMap::kEmptyCell) continue;
    if (o != pos || pos + static_cast<size_t>(present_bytes) > blob.size()) {
      corrupt("cell record offsets of band " + std::to_string(band) + " are inconsistent");
    }
    const uint64_t present = load_le(blob.data() + pos, present_bytes);
    if (present == 0 || (present & ~slot_bits) != 0) corrupt("a cell record names classes that do not exist");
    pos += static_cast<size_t>(present_bytes);
    const auto masks = static_cast<size_t>(std::popcount(present));
    if (pos + masks * static_cast<size_t>(mask_bytes) > blob.size()) corrupt("a cell record runs past its band");
    for (size_t m = 0; m < masks; ++m, pos += static_cast<size_t>(mask_bytes)) {
      const uint64_t lo = load_le(blob.data() + pos, std::min(mask_bytes, 8));
      const uint64_t hi = mask_bytes > 8 ? load_le(blob.data() + pos + 8, mask_bytes - 8) : 0;
      if ((lo | hi) == 0 || (lo & ~valid_lo) != 0 || (hi & ~valid_hi) != 0) {
        corrupt("a cell record has bins that do not exist");
      }
    }
  }
  if (pos != blob.size()) corrupt("band " + std::to_string(band) + " has bytes no cell uses");
}

}  // namespace

VisibilityMap::Layout VisibilityMap::layout() const {
  Layout l{level_id_, bins_,         max_range_m_, width_,       height_,     resolution_, origin_, slots_,
           grid_hash_, classes_hash_, objects_hash_, footprints_, offsets_,    {}};
  l.bands.reserve(bands_.size());
  for (const auto& b : bands_) l.bands.emplace_back(b.begin(), b.end() - static_cast<ptrdiff_t>(kBandPadding));
  return l;
}

VisibilityMap VisibilityMap::from_layout(Layout l) {
  if (l.bins < 1 || l.bins > kMaxVisibilityBins) corrupt("bin count " + std::to_string(l.bins) + " is out of range");
  if (!std::isfinite(l.max_range_m) || l.max_range_m < 0) corrupt("maximum range is not a number >= 0");
  if (l.width <= 0 || l.height <= 0 || !std::isfinite(l.resolution) || l.resolution <= 0 ||
      !std::isfinite(l.origin.x()) || !std::isfinite(l.origin.y())) {
    corrupt("grid geometry is invalid");
  }
  if (l.offsets.size() != static_cast<size_t>(l.width) * static_cast<size_t>(l.height)) {
    corrupt("cell count does not match the grid size");
  }
  if (l.bands.size() != static_cast<size_t>((l.height + kBandRows - 1) / kBandRows)) {
    corrupt("band count does not match the grid height");
  }
  check_slots(l.slots);
  check_footprints(l);
  VisibilityMap v;
  v.present_bytes_ = std::max(1, (l.slots.slots() + 7) / 8);
  v.mask_bytes_ = (l.bins + 7) / 8;
  for (size_t b = 0; b < l.bands.size(); ++b) check_band(l, b, v.present_bytes_, v.mask_bytes_);
  v.level_id_ = std::move(l.level_id);
  v.bins_ = l.bins;
  v.max_range_m_ = l.max_range_m;
  v.width_ = l.width;
  v.height_ = l.height;
  v.resolution_ = l.resolution;
  v.origin_ = l.origin;
  v.slots_ = std::move(l.slots);
  v.grid_hash_ = l.grid_hash;
  v.classes_hash_ = l.classes_hash;
  v.objects_hash_ = l.objects_hash;
  v.footprints_ = std::move(l.footprints);
  v.offsets_ = std::move(l.offsets);
  v.bands_ = std::move(l.bands);
  for (auto& b : v.bands_) {
    b.resize(b.size() + kBandPadding, 0);
    b.shrink_to_fit();
  }
  return v;
}

}  // namespace floorcue
