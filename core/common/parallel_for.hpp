#pragma once

#include <cstddef>
#include <functional>

namespace floorcue {

// Runs job(i) for i in [0, n) over `threads` workers (the calling thread is one of them). The
// first exception stops the others from taking new jobs and is rethrown once all have
// stopped. Which worker runs which job varies; results must not depend on it.
void parallel_for(size_t n, int threads, const std::function<void(size_t)>& job);

}  // namespace floorcue
