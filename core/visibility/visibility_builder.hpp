#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/visibility/ray_march.hpp"
#include "core/visibility/visibility_map.hpp"
#include "core/visibility/visibility_raster.hpp"

namespace floorcue {

// Fills the records of a VisibilityMap whose inputs (geometry, slots, hashes, footprints) are
// set: all of them (full build), or those of the (cell, bin) pairs whose rays meet a changed
// footprint (incremental update). Work is split into row bands handed out to `threads` threads;
// each band's bytes depend only on the raster, so the result does not depend on the thread
// count.
class VisibilityBuilder {
 public:
  static void compute_all(VisibilityMap& vis, const VisibilityRaster& raster, int threads);
  // `changed`: footprint boxes present before or after the edit but not both.
  static void recompute(VisibilityMap& vis, const VisibilityRaster& raster, const std::vector<GridBox>& changed,
                        int threads);
};

// Runs task(i) for i in [0, count) on `threads` threads (0 = hardware concurrency), the
// calling thread included. Tasks must be independent.
void parallel_tasks(int count, int threads, const std::function<void(int)>& task);

}  // namespace floorcue
