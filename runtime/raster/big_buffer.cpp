#include "runtime/raster/big_buffer.h"

#include <cstdint>
#include <sys/mman.h>

namespace lobe::raster {

namespace {
constexpr size_t kHugePage = size_t(2) << 20;
constexpr size_t kMapped = size_t(1) << 20; // from this size on, a mapping of its own
size_t mapped_size(size_t bytes) {
    return (bytes + kHugePage - 1) / kHugePage * kHugePage;
}
} // namespace

void* big_buffer_allocate(size_t bytes) {
    if (bytes < kMapped) return ::operator new(bytes);
    const size_t len = mapped_size(bytes);
    // map one huge page more than needed, then unmap what lies outside the aligned range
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

void big_buffer_free(void* p, size_t bytes) noexcept {
    if (!p) return;
    if (bytes < kMapped)
        ::operator delete(p);
    else
        munmap(p, mapped_size(bytes));
}

} // namespace lobe::raster
