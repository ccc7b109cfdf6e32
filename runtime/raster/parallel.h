// A minimal fork-join helper on std::thread.
#pragma once

#include <functional>

namespace lobe::raster::detail {

// Runs fn(item, thread) for every item in [0, count) on `threads` threads (the caller is thread 0). Items
// are handed out in increasing order by an atomic counter, so which thread runs an item varies; callers
// must make each item's result independent of that. After the first exception no new items start; it is
// rethrown once all threads have stopped.
void parallel_for(int threads, int count, const std::function<void(int item, int thread)>& fn);

} // namespace lobe::raster::detail
