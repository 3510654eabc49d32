#include "core/visibility/visibility_builder.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "core/common/little_endian.hpp"
#include "core/visibility/ray_reach.hpp"

namespace floorcue {

void parallel_tasks(int count, int threads, const std::function<void(int)>& task) {
  int n = threads > 0 ? threads : static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  n = std::max(1, std::min(n, count));
  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&] {
    for (int i = next++; i < count; i = next++) {
      try {
        task(i);
      } catch (...) {
        const std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

namespace {

struct Context {
  const VisibilityRaster& raster;
  std::vector<RayDirection> directions;
  double range_cells = 0.0;
  int bins = 0;
  int present_bytes = 0;
  int mask_bytes = 0;
  std::vector<RayPath> paths;  // of each direction, up to the range or across the grid
  // The raster with its border, in 16-bit labels when its classes fit (else 64-bit).
  std::optional<BorderedRaster<uint16_t>> narrow;
  std::optional<BorderedRaster<CellLabel>> wide;

  [[nodiscard]] CellLabel cast(const RayPath& path, int col, int row) const {
    return narrow ? cast_labels(*narrow, path, col, row) : cast_labels(*wide, path, col, row);
  }
};

Context make_context(const VisibilityRaster& raster, int bins, double range_cells, int present_bytes, int mask_bytes) {
  Context cx{raster, ray_directions(bins), range_cells, bins, present_bytes, mask_bytes, {}, {}, {}};
  for (const RayDirection& d : cx.directions)
    cx.paths.push_back(ray_path(d, cx.range_cells, raster.width + raster.height + 2, raster.width + 2));
  CellLabel present = 0;
  for (CellLabel l : raster.labels) present |= l & ~kBlockedLabel;
  if (present < BorderedRaster<uint16_t>::kBlocked) {
    cx.narrow.emplace(raster);
  } else {
    cx.wide.emplace(raster);
  }
  return cx;
}

size_t record_length(const uint8_t* record, const Context& cx) {
  return static_cast<size_t>(cx.present_bytes) +
         static_cast<size_t>(std::popcount(load_le(record, cx.present_bytes))) * static_cast<size_t>(cx.mask_bytes);
}

// Appends the record of a cell whose rays saw seen[k] in bin k; false (nothing appended)
// when no modelled class is visible.
bool append_record(const CellLabel* seen, const Context& cx, std::vector<uint8_t>& out) {
  CellLabel present = 0;
  for (int k = 0; k < cx.bins; ++k) present |= seen[k];
  if (present == 0) return false;
  store_le(out, present, cx.present_bytes);
  for (CellLabel rest = present; rest != 0; rest &= rest - 1) {
    const int slot = std::countr_zero(rest);
    BinMask m;
    for (int k = 0; k < cx.bins; ++k) {
      if (((seen[k] >> slot) & 1U) != 0) m.set(k);
    }
    store_le(out, m.lo, std::min(cx.mask_bytes, 8));
    if (cx.mask_bytes > 8) store_le(out, m.hi, cx.mask_bytes - 8);
  }
  return true;
}

// Inverse of append_record.
void decode_record(const uint8_t* record, const Context& cx, CellLabel* seen) {
  const uint64_t present = load_le(record, cx.present_bytes);
  const uint8_t* p = record + cx.present_bytes;
  for (uint64_t rest = present; rest != 0; rest &= rest - 1, p += cx.mask_bytes) {
    const int slot = std::countr_zero(rest);
    const BinMask m{load_le(p, std::min(cx.mask_bytes, 8)), cx.mask_bytes > 8 ? load_le(p + 8, cx.mask_bytes - 8) : 0};
    for (int k = 0; k < cx.bins; ++k) {
      if (m.test(k)) seen[k] |= CellLabel{1} << slot;
    }
  }
}

void finish_band(std::vector<uint8_t>& blob) {
  blob.resize(blob.size() + VisibilityMap::kBandPadding, 0);
  blob.shrink_to_fit();
}

std::pair<int, int> band_rows(int band, int height) {
  const int first = band * VisibilityMap::kBandRows;
  return {first, std::min(height, first + VisibilityMap::kBandRows)};
}

}  // namespace

void VisibilityBuilder::compute_all(VisibilityMap& vis, const VisibilityRaster& raster, int threads) {
  const Context cx = make_context(raster, vis.bins_, vis.max_range_m_ / vis.resolution_, vis.present_bytes_,
                                  vis.mask_bytes_);
  const int bands = (vis.height_ + VisibilityMap::kBandRows - 1) / VisibilityMap::kBandRows;
  vis.offsets_.assign(raster.labels.size(), VisibilityMap::kEmptyCell);
  vis.bands_.assign(static_cast<size_t>(bands), {});
  parallel_tasks(bands, threads, [&](int band) {
    std::vector<uint8_t> blob;
    // A row at a time, one direction at a time: the rays of one direction from neighbouring
    // cells are parallel and a cell apart, so they read the same cache lines of the labels
    // (all directions of one cell, then the next cell, read lines all over the map).
    const auto bins = static_cast<size_t>(cx.bins);
    std::vector<CellLabel> seen(static_cast<size_t>(vis.width_) * bins);
    const auto [first, end] = band_rows(band, vis.height_);
    for (int row = first; row < end; ++row) {
      for (size_t k = 0; k < bins; ++k) {
        const RayPath& path = cx.paths[k];
        for (int col = 0; col < vis.width_; ++col) {
          if ((raster.labels[raster.index(col, row)] & kBlockedLabel) != 0) continue;
          seen[static_cast<size_t>(col) * bins + k] = cx.cast(path, col, row);
        }
      }
      for (int col = 0; col < vis.width_; ++col) {
        const size_t i = raster.index(col, row);
        if ((raster.labels[i] & kBlockedLabel) != 0) continue;
        const size_t at = blob.size();
        if (append_record(&seen[static_cast<size_t>(col) * bins], cx, blob)) vis.offsets_[i] = static_cast<uint32_t>(at);
      }
    }
    finish_band(blob);
    vis.bands_[static_cast<size_t>(band)] = std::move(blob);
  });
}

namespace {

// (cell, bin) pairs whose rays reach one of the boxes, as sorted unique keys cell * 256 + bin.
std::vector<uint64_t> affected_pairs(const Context& cx, const std::vector<GridBox>& boxes, int threads) {
  const int tasks = static_cast<int>(boxes.size()) * cx.bins;
  std::vector<std::vector<uint32_t>> cells(static_cast<size_t>(tasks));
  parallel_tasks(tasks, threads, [&](int t) {
    const GridBox& box = boxes[static_cast<size_t>(t / cx.bins)];
    const RayDirection& d = cx.directions[static_cast<size_t>(t % cx.bins)];
    cells_reaching_box(cx.raster, d, cx.range_cells, box, cells[static_cast<size_t>(t)]);
  });
  std::vector<uint64_t> keys;
  for (int t = 0; t < tasks; ++t) {
    for (uint32_t c : cells[static_cast<size_t>(t)]) keys.push_back(uint64_t{c} * 256 + static_cast<uint64_t>(t % cx.bins));
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

}  // namespace

void VisibilityBuilder::recompute(VisibilityMap& vis, const VisibilityRaster& raster,
                                  const std::vector<GridBox>& changed, int threads) {
  const Context cx = make_context(raster, vis.bins_, vis.max_range_m_ / vis.resolution_, vis.present_bytes_,
                                  vis.mask_bytes_);
  const std::vector<uint64_t> keys = affected_pairs(cx, changed, threads);
  // Group by band: per band the affected cells in order, each with its bins.
  std::vector<std::vector<std::pair<uint32_t, BinMask>>> per_band(vis.bands_.size());
  const auto row_width = static_cast<uint64_t>(vis.width_);
  for (uint64_t key : keys) {
    const auto cell = static_cast<uint32_t>(key / 256);
    auto& list = per_band[static_cast<size_t>(cell / row_width / VisibilityMap::kBandRows)];
    if (list.empty() || list.back().first != cell) list.push_back({cell, BinMask{}});
    list.back().second.set(static_cast<int>(key % 256));
  }
  std::vector<int> bands;
  for (size_t b = 0; b < per_band.size(); ++b) {
    if (!per_band[b].empty()) bands.push_back(static_cast<int>(b));
  }
  parallel_tasks(static_cast<int>(bands.size()), threads, [&](int t) {
    const int band = bands[static_cast<size_t>(t)];
    const auto& cells = per_band[static_cast<size_t>(band)];
    const std::vector<uint8_t>& old = vis.bands_[static_cast<size_t>(band)];
    std::vector<uint8_t> blob;
    blob.reserve(old.size());
    size_t next = 0;
    CellLabel seen[kMaxVisibilityBins];
    const auto [first, end] = band_rows(band, vis.height_);
    for (size_t i = raster.index(0, first); i < raster.index(0, end); ++i) {
      const uint32_t o = vis.offsets_[i];
      if (next < cells.size() && cells[next].first == i) {
        std::fill(seen, seen + cx.bins, CellLabel{0});
        if (o != VisibilityMap::kEmptyCell) decode_record(old.data() + o, cx, seen);
        const int col = static_cast<int>(i % row_width);
        const int row = static_cast<int>(i / row_width);
        for (int k = 0; k < cx.bins; ++k) {
          if (cells[next].second.test(k)) {
            seen[k] = cx.cast(cx.paths[static_cast<size_t>(k)], col, row);
          }
        }
        ++next;
        const size_t at = blob.size();
        vis.offsets_[i] = append_record(seen, cx, blob) ? static_cast<uint32_t>(at) : VisibilityMap::kEmptyCell;
      } else if (o != VisibilityMap::kEmptyCell) {
        vis.offsets_[i] = static_cast<uint32_t>(blob.size());
        blob.insert(blob.end(), old.begin() + o, old.begin() + o + static_cast<ptrdiff_t>(record_length(old.data() + o, cx)));
      }
    }
    finish_band(blob);
    vis.bands_[static_cast<size_t>(band)] = std::move(blob);
  });
}

}  // namespace floorcue
