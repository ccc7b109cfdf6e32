#include "runtime/raster/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace lobe::raster::detail {

void parallel_for(int threads, int count, const std::function<void(int, int)>& fn) {
    if (count <= 0) return;
    threads = std::clamp(threads, 1, count);
    std::atomic<int> next{0};
    std::atomic<bool> stop{false};
    std::exception_ptr error;
    std::mutex error_mutex;
    auto work = [&](int thread) {
        for (;;) {
            if (stop.load(std::memory_order_relaxed)) return;
            int item = next.fetch_add(1, std::memory_order_relaxed);
            if (item >= count) return;
            try {
                fn(item, thread);
            } catch (...) {
                std::lock_guard<std::mutex> lock(error_mutex);
                if (!error) error = std::current_exception();
                stop = true;
            }
        }
    };
    std::vector<std::thread> pool;
    pool.reserve(size_t(threads - 1));
    for (int t = 1; t < threads; ++t) pool.emplace_back(work, t);
    work(0);
    for (std::thread& t : pool) t.join();
    if (error) std::rethrow_exception(error);
}

} // namespace lobe::raster::detail
