// The memory floor of a skinning call, measured rather than assumed: STREAM's triad
// (a[i] = b[i] + s * c[i], McCalpin) on buffers as large as the kernel's data, on the same
// threads, in the same run. `marionette bench skin` divides the bytes a kernel must move by
// this bandwidth and reports how far the kernel is from it.
#pragma once

#include <cstddef>

#include "core/skinning/thread_pool.hpp"

namespace marionette {

struct TriadResult {
    double bytesPerSecond = 0.0;  // STREAM's count: 12 bytes an element (two read, one written)
    double bestBytesPerSecond = 0.0;
    std::size_t bytes = 0;        // the three arrays together
};

// Runs the triad over three float arrays of `bytes` in all (at least 3 KB), split over
// `threads` of `pool` as the kernels split their blocks, repeated for about `minTime`
// seconds (at least 5 runs after a warm-up): the median and the best run's bandwidth.
TriadResult measureTriad(std::size_t bytes, ThreadPool& pool, int threads, double minTime);

}  // namespace marionette
