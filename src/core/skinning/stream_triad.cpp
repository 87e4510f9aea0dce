#include "core/skinning/stream_triad.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <vector>

#include "core/skinning/fast_skinning.hpp"
#include "core/skinning/huge_pages.hpp"
#include "core/skinning/kernels/kernel_args.hpp"

namespace marionette {

namespace {
// n floats from a 64-byte boundary (the kernels' outputs are cache-line sized blocks), in
// storage allocated as PackedSkin allocates the kernels' arrays: in huge pages where granted
// (huge_pages.hpp), so that the floor is this memory's, not slower 4 KiB pages'.
constexpr std::size_t kLineFloats = 64 / sizeof(float);
float* makeBuffer(std::vector<float>& storage, std::size_t n, float value) {
    reserveInHugePages(storage, n + kLineFloats - 1);
    storage.assign(n + kLineFloats - 1, value);
    const auto misalignment = reinterpret_cast<std::uintptr_t>(storage.data()) % 64;
    return storage.data() + (misalignment ? (64 - misalignment) / sizeof(float) : 0);
}
}  // namespace

TriadResult measureTriad(std::size_t bytes, ThreadPool& pool, int threads, double minTime) {
    const std::size_t n = std::max<std::size_t>(bytes / (3 * sizeof(float)), 256);
    std::vector<float> a, b, c;
    float* pa = makeBuffer(a, n, 0.0f);
    const float* pb = makeBuffer(b, n, 1.0f);
    const float* pc = makeBuffer(c, n, 2.0f);
    const float s = 3.0f;
    threads = std::max(1, std::min(threads, pool.threadCount()));
    const skinning_detail::TriadKernel kernel = bestSimdLevel() == SimdLevel::Avx512 ? skinning_detail::triadAvx512
                                                : bestSimdLevel() == SimdLevel::Avx2 ? skinning_detail::triadAvx2
                                                                                     : skinning_detail::triadSse2;
    const std::size_t grain = (n + threads - 1) / threads;
    auto triad = [&] {
        pool.parallelFor(n, grain, [&](std::size_t i0, std::size_t i1) { kernel(pa + i0, pb + i0, pc + i0, s, i1 - i0); });
    };
    using Clock = std::chrono::steady_clock;
    triad();  // the warm-up: pages mapped, caches filled as they would be
    std::vector<double> runs;
    const auto start = Clock::now();
    while (runs.size() < 5 || std::chrono::duration<double>(Clock::now() - start).count() < minTime) {
        const auto t0 = Clock::now();
        triad();
        runs.push_back(std::chrono::duration<double>(Clock::now() - t0).count());
    }
    std::sort(runs.begin(), runs.end());
    TriadResult r;
    r.bytes = 3 * n * sizeof(float);
    r.bytesPerSecond = static_cast<double>(r.bytes) / runs[runs.size() / 2];
    r.bestBytesPerSecond = static_cast<double>(r.bytes) / runs.front();
    // Keep the result observable, so the loop is not optimized away.
    volatile float sink = pa[n / 2];
    (void)sink;
    return r;
}

}  // namespace marionette
