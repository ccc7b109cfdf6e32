// An allocator for the large, short-lived buffers of one render (set-up triangles, the OBJ text and
// its elements, per-face data): resize() leaves elements uninitialized (default-initialized), and a
// block of 1 MB or more is mapped on its own, 2 MB-aligned, with madvise(MADV_HUGEPAGE). On this
// project's VMs every page fault is expensive (a fifth of a 1M-triangle render was the kernel's
// fault path, `perf`), and transparent huge pages are enabled for madvise'd memory only: one fault
// per 2 MB instead of 512. Where huge pages are off the block is ordinary anonymous memory.
#pragma once

#include <cstddef>
#include <new>
#include <utility>
#include <vector>

namespace lobe::raster {

void* big_buffer_allocate(size_t bytes);              // throws std::bad_alloc
void big_buffer_free(void* p, size_t bytes) noexcept; // bytes: as allocated

template <class T> struct BigBufferAllocator {
    using value_type = T;
    BigBufferAllocator() = default;
    template <class U> BigBufferAllocator(const BigBufferAllocator<U>&) noexcept {}
    T* allocate(size_t n) { return static_cast<T*>(big_buffer_allocate(n * sizeof(T))); }
    void deallocate(T* p, size_t n) noexcept { big_buffer_free(p, n * sizeof(T)); }
    template <class U> void construct(U* p) noexcept { ::new (static_cast<void*>(p)) U; }
    template <class U, class... A> void construct(U* p, A&&... a) {
        ::new (static_cast<void*>(p)) U(std::forward<A>(a)...);
    }
    template <class U> bool operator==(const BigBufferAllocator<U>&) const noexcept { return true; }
};

template <class T> using BigVector = std::vector<T, BigBufferAllocator<T>>;

} // namespace lobe::raster
