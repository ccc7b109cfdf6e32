#include "runtime/raster/big_buffer.h"

#include <algorithm>
#include <cstdint>
#include <mutex>
#include <sys/mman.h>
#include <vector>

namespace lobe::raster {

namespace {

constexpr size_t kHugePage = size_t(2) << 20;
constexpr size_t kMapped = size_t(1) << 20;     // from this size on, memory of the mappings below
constexpr size_t kKeptAtMost = size_t(1) << 30; // freed mappings kept for reuse, in bytes

size_t mapped_size(size_t bytes) {
    return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}

// Freed blocks (2 MB-aligned, whole huge pages) are kept and carved for later requests: the stages
// of a render free large buffers (the OBJ text, its elements, the normals' data) just before the
// next needs as much (the set-up triangles), and memory the process already touched costs neither
// page faults nor the kernel's zeroing (perf: clear_page was a fifth of the 1M-triangle render).
struct Kept {
    std::mutex mutex;
    std::vector<std::pair<uintptr_t, size_t>> blocks;
    size_t bytes = 0;
};
Kept& kept() {
    static Kept* k = new Kept; // never destroyed: buffers may be freed during static destruction
    return *k;
}

void* map_new(size_t len) {
    // one huge page more than needed, then what lies outside the aligned range unmapped
    void* raw = mmap(nullptr, len + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    const uintptr_t start = reinterpret_cast<uintptr_t>(raw);
    const uintptr_t aligned = (start + kHugePage - 1) / kHugePage * kHugePage;
    if (aligned > start) munmap(raw, aligned - start);
    const uintptr_t end = start + len + kHugePage;
    if (end > aligned + len) munmap(reinterpret_cast<void*>(aligned + len), end - (aligned + len));
    void* p = reinterpret_cast<void*>(aligned);
    madvise(p, len, MADV_HUGEPAGE); // a hint: without huge pages the memory is as good
    return p;
}

} // namespace

void* big_buffer_allocate(size_t bytes) {
    if (bytes < kMapped) return ::operator new(bytes);
    const size_t len = mapped_size(bytes);
    {
        Kept& k = kept();
        std::lock_guard<std::mutex> lock(k.mutex);
        auto best = k.blocks.end();
        for (auto it = k.blocks.begin(); it != k.blocks.end(); ++it)
            if (it->second >= len && (best == k.blocks.end() || it->second < best->second)) best = it;
        if (best != k.blocks.end()) {
            const uintptr_t p = best->first;
            k.bytes -= len;
            if (best->second == len)
                k.blocks.erase(best);
            else
                best->first += len, best->second -= len;
            return reinterpret_cast<void*>(p);
        }
    }
    return map_new(len);
}

void big_buffer_free(void* p, size_t bytes) noexcept {
    if (!p) return;
    if (bytes < kMapped) return ::operator delete(p);
    const size_t len = mapped_size(bytes);
    Kept& k = kept();
    {
        std::lock_guard<std::mutex> lock(k.mutex);
        if (k.bytes + len <= kKeptAtMost) {
            try {
                k.blocks.emplace_back(reinterpret_cast<uintptr_t>(p), len);
                k.bytes += len;
                return;
            } catch (...) { // no memory for the list: give the block back instead
            }
        }
    }
    munmap(p, len);
}

} // namespace lobe::raster
