// Room for the big arrays the skinning kernels stream, in 2 MiB pages where Linux allows it:
// PackedSkin's, `bench skin`'s outputs and the memory floor's triad buffers (so the floor is
// measured on memory allocated the same way as the kernel's data).
//
// With transparent huge pages in "madvise" mode (a common default) the heap is mapped in
// 4 KiB pages: a 1M-vertex skin's ~80 MB is some 20,000 of them, a TLB miss every 4 KiB of
// each of the kernel's seven streams, and the hardware prefetchers stop at every 4 KiB
// boundary. Measured on the 2-core AMD EPYC of docs/performance.md, busy, in alternating
// runs: LBS at 1M vertices on 2 threads 15-20% faster with its arrays in 2 MiB pages (`bench
// skin`); on 1 thread 3-13% less thread CPU time, though `bench skin`'s wall clock did not
// show it (to be measured again on a quiet machine).
//
// The advice must come before the memory is first written (a page already mapped stays
// small), so reserve() first, advise, then fill. Only the whole 2 MiB pages inside the
// allocation can be huge; the advice may also be refused (THP "never", no free 2 MiB page, or
// memory the allocator hands back from an earlier use): the memory is then what it would have
// been, and nothing but the speed depends on it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace marionette {

inline constexpr std::size_t kHugePageBytes = std::size_t{2} << 20;

// Asks for the whole 2 MiB pages within [p, p + bytes) to be backed by huge pages.
inline void adviseHugePages(void* p, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    const auto begin = reinterpret_cast<std::uintptr_t>(p);
    const std::uintptr_t first = (begin + kHugePageBytes - 1) / kHugePageBytes * kHugePageBytes;
    const std::uintptr_t last = (begin + bytes) / kHugePageBytes * kHugePageBytes;
    if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
    (void)p;
    (void)bytes;
#endif
}

// Makes v (left empty) able to hold n elements without reallocating, in huge pages where
// they are granted. Call it before the first write of v's elements (assign, resize).
template <class T>
void reserveInHugePages(std::vector<T>& v, std::size_t n) {
    v.clear();
    v.shrink_to_fit();
    v.reserve(n);
    if (n * sizeof(T) >= kHugePageBytes) adviseHugePages(v.data(), n * sizeof(T));
}

}  // namespace marionette
