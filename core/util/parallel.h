#pragma once
// parallelFor: runs fn(i) for i in [0, n) on `threads` worker threads (default: hardware threads),
// dynamic scheduling one index at a time. The first exception thrown by fn is rethrown after all
// workers stopped; remaining indices are skipped.
#include <cstddef>
#include <functional>

namespace proreff {

void parallelFor(size_t n, const std::function<void(size_t)>& fn, int threads = 0);

}  // namespace proreff
