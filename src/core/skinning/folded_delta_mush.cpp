#include "core/skinning/folded_delta_mush.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <functional>
#include <immintrin.h>
#include <limits>
#include <stdexcept>
#include <string>

namespace marionette {

namespace {

constexpr int kLanes = 16;  // one AVX-512 register of floats; AVX2 and SSE take a block in steps
constexpr std::size_t kBlocksPerTask = 256;  // 4096 vertices: below that another thread costs more than it saves
// Blocks are sorted (by entry count, by chain length) only within windows of this many
// vertices, which keeps the mesh's order: the gathers stay near each other, and the blend
// of a window's welded vertices is its own blocks, kWindowBlocks of them.
constexpr std::size_t kSortWindow = 64 * kLanes;
constexpr std::size_t kWindowBlocks = kSortWindow / kLanes;
// Banded apply when few vertex blocks (one in kFarBlocksPerBlock, as a tube's cap centers
// or the last block's padding, which reads vertex 0) read further than this from the blend's
// front: 4096 smoothed positions, 64 KiB, well within a core's L2 with the streams passing
// through. (Any order gives the right result; this is about speed: with several threads,
// the blocks that read far back run after the parts, on one.)
constexpr std::size_t kBandedSpan = 4 * kWindowBlocks;
constexpr std::size_t kFarBlocksPerBlock = 64;
// The blend runs ahead of the frames by at least this many blocks at a time (8192 vertices,
// 128 KiB of smoothed positions): long enough runs of each stage for the prefetchers.
constexpr std::size_t kBandStep = 8 * kWindowBlocks;

std::size_t blocksOf(std::size_t count) { return (count + kLanes - 1) / kLanes; }

using BlockRange = std::function<void(std::size_t, std::size_t)>;

int threadsFor(const SkinOptions& options, std::size_t blocks) {
    const ThreadPool& pool = options.pool ? *options.pool : ThreadPool::shared();
    const int threads = options.maxThreads > 0 ? std::min(options.maxThreads, pool.threadCount()) : pool.threadCount();
    return blocks < 2 * kBlocksPerTask ? 1 : threads;
}

void parallelBlocks(const SkinOptions& options, std::size_t blocks, const BlockRange& body) {
    const int threads = threadsFor(options, blocks);
    if (threads <= 1) return body(0, blocks);
    ThreadPool& pool = options.pool ? *options.pool : ThreadPool::shared();
    pool.parallelFor(blocks, std::max(kBlocksPerTask, (blocks + threads - 1) / threads), body);
}

// Which blend blocks each vertex block reads (FoldedDeltaMush::blendLowest_, blendNeeded_,
// blendFar_).
struct Bands {
    std::span<const std::uint32_t> lowest, needed;
    std::span<const std::uint8_t> far;
    std::size_t blendBlocks;
};

// The blend and the frames interleaved, band by band: each part of the vertex blocks (one
// a thread) blends the bands its blocks read just before they read them, so that the
// smoothed positions go from the blend to the frames through the cache, not memory. A
// part's first few blocks read the band before its own, the previous part's, and a few
// blocks read far from their own (FoldedDeltaMush::blendFar_): they run after all parts
// are done.
void runBanded(const SkinOptions& options, const Bands& bands, const BlockRange& blend, const BlockRange& frames) {
    const std::size_t frameBlocks = bands.lowest.size();
    const int parts = std::max(1, threadsFor(options, frameBlocks));
    auto frameStart = [&](int p) { return frameBlocks * std::size_t(p) / std::size_t(parts); };
    auto blendStart = [&](int p) -> std::size_t {
        return p == 0 ? 0 : p == parts ? bands.blendBlocks : bands.needed[frameStart(p) - 1];
    };
    auto deferred = [&](std::size_t f, std::size_t b0) { return bands.far[f] || bands.lowest[f] < b0; };
    auto part = [&](int p) {
        const std::size_t b0 = blendStart(p), b1 = blendStart(p + 1), f1 = frameStart(p + 1);
        std::size_t done = b0;
        for (std::size_t f = frameStart(p); f < f1;) {
            if (deferred(f, b0)) {
                ++f;
                continue;
            }
            if (bands.needed[f] > done) {
                const std::size_t next = std::min(b1, std::max<std::size_t>(bands.needed[f], done + kBandStep));
                blend(done, next);
                done = next;
            }
            std::size_t e = f + 1;
            while (e < f1 && bands.needed[e] <= done && !deferred(e, b0)) ++e;
            frames(f, e);
            f = e;
        }
        if (done < b1) blend(done, b1);
    };
    if (parts == 1) {
        part(0);
    } else {
        ThreadPool& pool = options.pool ? *options.pool : ThreadPool::shared();
        pool.run(parts, part);
    }
    for (int p = 0; p < parts; ++p)
        for (std::size_t f = frameStart(p); f < frameStart(p + 1); ++f)
            if (deferred(f, blendStart(p))) frames(f, f + 1);
}

// What the per-frame loops read and write, as plain pointers (the SIMD bodies below are
// compiled once per instruction set and must see nothing else).
struct FrameArgs {
    // blend
    const std::uint32_t* blendRow;
    const std::int32_t* blendVertex;  // the welded vertex of each lane (padding: a spare slot)
    const std::uint8_t* blendRun;     // per block: 1 where its lanes are 16 consecutive welded vertices
    const std::int32_t* blendJoint;
    const float *ux, *uy, *uz, *uw;
    const float* table;  // 12 rows of `joints` entries: the linear part column by column, then the translation
    int joints;
    float* s;  // smoothed positions, per welded vertex (whole blocks): x y z and a spare, 16 bytes each
    // frames
    const std::int32_t* vertexWelded;
    const std::int32_t* slotVertex;  // the vertex each lane writes
    const std::uint32_t* ringRow;
    const std::int32_t* ring;  // each lane's fan as chains of welded neighbors (FoldedDeltaMush::ring_)
    const std::uint8_t* runBlock;  // per block: its lanes' points are runs (FoldedDeltaMush::runBlock_)
    const float *dx, *dy, *dz, *mx, *my, *mz;
    std::size_t vertexCount;
    float* outPositions;  // x y z per vertex
    float* outNormals;    // same, or nullptr
};

// s_i = sum_j M_j u_ij over block b's rows.
__attribute__((always_inline)) inline void blendBlock(const FrameArgs& a, std::size_t b) {
    float x[kLanes] = {}, y[kLanes] = {}, z[kLanes] = {};
    const int J = a.joints;
    const float* t = a.table;
    for (std::uint32_t r = a.blendRow[b]; r < a.blendRow[b + 1]; ++r) {
        const std::size_t o = std::size_t(r) * kLanes;
#pragma omp simd
        for (int l = 0; l < kLanes; ++l) {
            const int j = a.blendJoint[o + l];
            const float px = a.ux[o + l], py = a.uy[o + l], pz = a.uz[o + l], pw = a.uw[o + l];
            x[l] += t[0 * J + j] * px + t[3 * J + j] * py + t[6 * J + j] * pz + t[9 * J + j] * pw;
            y[l] += t[1 * J + j] * px + t[4 * J + j] * py + t[7 * J + j] * pz + t[10 * J + j] * pw;
            z[l] += t[2 * J + j] * px + t[5 * J + j] * py + t[8 * J + j] * pz + t[11 * J + j] * pw;
        }
    }
    const std::size_t o = b * kLanes;
    for (int l = 0; l < kLanes; ++l) {
        const int w = a.blendVertex[o + l];
        a.s[4 * w] = x[l], a.s[4 * w + 1] = y[l], a.s[4 * w + 2] = z[l];
    }
}

// 16 lanes' smoothed positions, lane l's from welded vertex index[l]: as 16-byte rows
// (x y z spare), 8 lanes from 8 loads and a 4x4 transpose in each half of a 256-bit
// register, where a gather per coordinate costs 24 loads' worth (gathers are slow on
// AMD's cores and not fast on Intel's). The baseline reads them one by one.
// (GCC's generic vectors, not intrinsics: they inline into each instruction set's copy.)
using Row4 = float __attribute__((vector_size(16)));
using Row8 = float __attribute__((vector_size(32)));

// Where lane l's point is: gathered through an index a lane, or the l-th of a run of
// consecutive points, whose addresses need no index loads.
struct GatheredPoints {
    const float* s;
    const std::int32_t* index;
    __attribute__((always_inline)) const float* operator()(int l) const { return s + 4 * std::size_t(index[l]); }
};
struct RunOfPoints {
    const float* first;
    __attribute__((always_inline)) const float* operator()(int l) const { return first + 4 * l; }
};

template <class PointAt>
__attribute__((always_inline)) inline void loadPointsTransposed(PointAt at, float* x, float* y, float* z) {
    for (int h = 0; h < kLanes; h += 8) {
        Row4 p[8];
        for (int l = 0; l < 8; ++l) std::memcpy(&p[l], at(h + l), sizeof p[l]);
        // r_k: lanes k and k + 4, x y z spare each; then the 4x4 transpose in each half.
        const Row8 r0 = __builtin_shufflevector(p[0], p[4], 0, 1, 2, 3, 4, 5, 6, 7);
        const Row8 r1 = __builtin_shufflevector(p[1], p[5], 0, 1, 2, 3, 4, 5, 6, 7);
        const Row8 r2 = __builtin_shufflevector(p[2], p[6], 0, 1, 2, 3, 4, 5, 6, 7);
        const Row8 r3 = __builtin_shufflevector(p[3], p[7], 0, 1, 2, 3, 4, 5, 6, 7);
        const Row8 t0 = __builtin_shufflevector(r0, r1, 0, 8, 1, 9, 4, 12, 5, 13);  // x0 x1 y0 y1 | x4 x5 y4 y5
        const Row8 t1 = __builtin_shufflevector(r0, r1, 2, 10, 3, 11, 6, 14, 7, 15);  // z0 z1 . . | z4 z5 . .
        const Row8 t2 = __builtin_shufflevector(r2, r3, 0, 8, 1, 9, 4, 12, 5, 13);
        const Row8 t3 = __builtin_shufflevector(r2, r3, 2, 10, 3, 11, 6, 14, 7, 15);
        const Row8 xs = __builtin_shufflevector(t0, t2, 0, 1, 8, 9, 4, 5, 12, 13);
        const Row8 ys = __builtin_shufflevector(t0, t2, 2, 3, 10, 11, 6, 7, 14, 15);
        const Row8 zs = __builtin_shufflevector(t1, t3, 0, 1, 8, 9, 4, 5, 12, 13);
        std::memcpy(x + h, &xs, sizeof xs);
        std::memcpy(y + h, &ys, sizeof ys);
        std::memcpy(z + h, &zs, sizeof zs);
    }
}

// `run`: index[l] is index[0] + l (only read where kVectorLoads).
template <bool kVectorLoads>
__attribute__((always_inline)) inline void loadPoints(const float* s, const std::int32_t* index, bool run, float* x, float* y,
                                                      float* z) {
    if constexpr (kVectorLoads) {
        if (run) loadPointsTransposed(RunOfPoints{s + 4 * std::size_t(index[0])}, x, y, z);
        else loadPointsTransposed(GatheredPoints{s, index}, x, y, z);
    } else {
        for (int l = 0; l < kLanes; ++l) {
            const float* p = s + 4 * std::size_t(index[l]);
            x[l] = p[0], y[l] = p[1], z[l] = p[2];
        }
    }
}

// A frame the branch-free lanes could not build (a zero or non-finite normal, a tangent
// too short): DeltaMush::frameAt's fallbacks, in scalar code.
void frameFallback(const FrameArgs& a, std::size_t v, int f, const Vec3& fanSum, Vec3& tangent, Vec3& bitangent,
                   Vec3& normal) {
    const float len = fanSum.norm();
    normal = len > 0.0f && std::isfinite(len) ? Vec3(fanSum / len) : Vec3::UnitZ();
    const int w = a.vertexWelded[v];
    Vec3 t = Vec3::Zero();
    if (f != w) {
        const Vec3 edge(a.s[4 * f] - a.s[4 * w], a.s[4 * f + 1] - a.s[4 * w + 1], a.s[4 * f + 2] - a.s[4 * w + 2]);
        t = edge - normal.dot(edge) * normal;
        if (!(t.norm() > 1e-6f * edge.norm())) t = Vec3::Zero();
    }
    tangent = t.isZero() ? normal.unitOrthogonal() : Vec3(t.normalized());
    bitangent = normal.cross(tangent);
}

// The smoothed surface's normal at a vertex p straight from its ring, with no face pass:
// a fan triangle (p, a, b) adds (a - p) x (b - p), the unnormalized face normal that
// DeltaMush::frameAt sums (any corner's cross product is the same one), and along the
// ring's cycle r_0, r_1, ..., r_0 (fanChains) each neighbor's offset r_k - p is gathered
// once and serves both triangles it is a corner of: 7 gathered points a vertex of
// valence 6 where a face pass and the fan's face normals took about 14. r_0 is the first
// neighbor, whose offset is also the tangent's edge, and stays in registers to close the
// cycle.
template <bool kVectorLoads>
__attribute__((always_inline)) inline void frameBlock(const FrameArgs& a, std::size_t b) {
    float nx[kLanes] = {}, ny[kLanes] = {}, nz[kLanes] = {};
    float sx[kLanes], sy[kLanes], sz[kLanes], e0[kLanes], e1[kLanes], e2[kLanes], cx[kLanes], cy[kLanes], cz[kLanes];
    float gx[kLanes], gy[kLanes], gz[kLanes];
    const std::size_t o = b * kLanes;
    const std::uint32_t r0 = a.ringRow[b], r1 = a.ringRow[b + 1];
    const bool run = a.runBlock[b];
    loadPoints<kVectorLoads>(a.s, a.vertexWelded + o, run, sx, sy, sz);
    loadPoints<kVectorLoads>(a.s, a.ring + std::size_t(r0) * kLanes, run, e0, e1, e2);
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
        e0[l] -= sx[l], e1[l] -= sy[l], e2[l] -= sz[l];
        cx[l] = e0[l], cy[l] = e1[l], cz[l] = e2[l];
    }
    for (std::uint32_t r = r0 + 1; r < r1; ++r) {
        loadPoints<kVectorLoads>(a.s, a.ring + std::size_t(r) * kLanes, run, gx, gy, gz);
#pragma omp simd
        for (int l = 0; l < kLanes; ++l) {
            const float qx = gx[l] - sx[l], qy = gy[l] - sy[l], qz = gz[l] - sz[l];
            nx[l] += cy[l] * qz - cz[l] * qy;
            ny[l] += cz[l] * qx - cx[l] * qz;
            nz[l] += cx[l] * qy - cy[l] * qx;
            cx[l] = qx, cy[l] = qy, cz[l] = qz;
        }
    }
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {  // the cycle's closing pair: the last entry and the first
        nx[l] += cy[l] * e2[l] - cz[l] * e1[l];
        ny[l] += cz[l] * e0[l] - cx[l] * e2[l];
        nz[l] += cx[l] * e1[l] - cy[l] * e0[l];
    }
    float px[kLanes], py[kLanes], pz[kLanes], qx[kLanes], qy[kLanes], qz[kLanes];
    int ok[kLanes];
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
        const float len2 = nx[l] * nx[l] + ny[l] * ny[l] + nz[l] * nz[l];
        // No branch may be left in this loop, or GCC does not vectorize it at all ("control
        // flow in loop"): `ok ? x : 1` under the square root let it skip the multiplies by
        // 1 / sqrt(1) with a jump around a call it cannot if-convert. Taking the least
        // positive float instead (a select, nothing to fold) leaves every lane that is ok unchanged
        // (the others are rebuilt by frameFallback below whatever they hold).
        const int okNormal = (len2 > 0.0f) & (len2 <= 3.0e38f);  // false for NaN too
        constexpr float kLeast = std::numeric_limits<float>::denorm_min();
        const float invN = 1.0f / __builtin_sqrtf(len2 > kLeast ? len2 : kLeast);
        const float n0 = nx[l] * invN, n1 = ny[l] * invN, n2 = nz[l] * invN;
        const float dn = n0 * e0[l] + n1 * e1[l] + n2 * e2[l];
        float t0 = e0[l] - dn * n0, t1 = e1[l] - dn * n1, t2 = e2[l] - dn * n2;
        const float tt = t0 * t0 + t1 * t1 + t2 * t2, ee = e0[l] * e0[l] + e1[l] * e1[l] + e2[l] * e2[l];
        const int okTangent = tt > 1e-12f * ee;  // |t| > 1e-6 |e|, as frameAt asks
        const float invT = 1.0f / __builtin_sqrtf(tt > kLeast ? tt : kLeast);
        t0 *= invT, t1 *= invT, t2 *= invT;
        const float b0 = n1 * t2 - n2 * t1, b1 = n2 * t0 - n0 * t2, b2 = n0 * t1 - n1 * t0;
        const float d0 = a.dx[o + l], d1 = a.dy[o + l], d2 = a.dz[o + l];
        px[l] = sx[l] + d0 * t0 + d1 * b0 + d2 * n0;
        py[l] = sy[l] + d0 * t1 + d1 * b1 + d2 * n1;
        pz[l] = sz[l] + d0 * t2 + d1 * b2 + d2 * n2;
        const float m0 = a.mx[o + l], m1 = a.my[o + l], m2 = a.mz[o + l];
        qx[l] = m0 * t0 + m1 * b0 + m2 * n0;
        qy[l] = m0 * t1 + m1 * b1 + m2 * n1;
        qz[l] = m0 * t2 + m1 * b2 + m2 * n2;
        ok[l] = okNormal & okTangent;
    }
    // One test a block, not one a lane (a reduction in the loop above made GCC leave it
    // half as wide and not unrolled).
    int failed = 0;
    for (int l = 0; l < kLanes; ++l) failed |= !ok[l];
    const int lanes = static_cast<int>(std::min<std::size_t>(kLanes, a.vertexCount - o));
    for (int l = 0; failed && l < lanes; ++l) {
        if (!ok[l]) {
            Vec3 t, bt, n;
            frameFallback(a, o + l, a.ring[std::size_t(r0) * kLanes + l], Vec3(nx[l], ny[l], nz[l]), t, bt, n);
            const Vec3 p = Vec3(sx[l], sy[l], sz[l]) + a.dx[o + l] * t + a.dy[o + l] * bt + a.dz[o + l] * n;
            const Vec3 q = a.mx[o + l] * t + a.my[o + l] * bt + a.mz[o + l] * n;
            px[l] = p.x(), py[l] = p.y(), pz[l] = p.z(), qx[l] = q.x(), qy[l] = q.y(), qz[l] = q.z();
        }
    }
    if (run) {  // 16 consecutive vertices: x y z of each, one after the other, in vector stores
        float* out = a.outPositions + 3 * std::size_t(a.slotVertex[o]);
#pragma omp simd
        for (int l = 0; l < kLanes; ++l) out[3 * l] = px[l], out[3 * l + 1] = py[l], out[3 * l + 2] = pz[l];
        if (!a.outNormals) return;
        float* on = a.outNormals + 3 * std::size_t(a.slotVertex[o]);
#pragma omp simd
        for (int l = 0; l < kLanes; ++l) on[3 * l] = qx[l], on[3 * l + 1] = qy[l], on[3 * l + 2] = qz[l];
        return;
    }
    for (int l = 0; l < lanes; ++l) {
        const std::size_t v = std::size_t(a.slotVertex[o + l]);
        float* out = a.outPositions + 3 * v;
        out[0] = px[l], out[1] = py[l], out[2] = pz[l];
        if (a.outNormals) {
            float* on = a.outNormals + 3 * v;
            on[0] = qx[l], on[1] = qy[l], on[2] = qz[l];
        }
    }
}

enum class Stage { Blend, Frames };

template <bool kVectorLoads>
__attribute__((always_inline)) inline void runStage(Stage stage, const FrameArgs& a, std::size_t b0, std::size_t b1) {
    for (std::size_t b = b0; b < b1; ++b) {
        if (stage == Stage::Blend) blendBlock(a, b);
        else frameBlock<kVectorLoads>(a, b);
    }
}

// Compiled for AVX-512, for AVX2 + FMA and for the x86-64 baseline; the best the CPU (and
// SkinOptions::simd) allows is used. The tuning named with each asks GCC for hardware
// gathers (its generic tuning emulates them lane by lane, which made these loops scalar);
// tuning changes only instruction choice and scheduling, never which CPUs can run the code.
using StageFn = void (*)(Stage, const FrameArgs&, std::size_t, std::size_t);
__attribute__((target("arch=x86-64-v4,tune=icelake-server"))) void runStageAvx512(Stage s, const FrameArgs& a, std::size_t b0, std::size_t b1) {
    runStage<true>(s, a, b0, b1);
}
__attribute__((target("arch=x86-64-v3,tune=skylake"))) void runStageAvx2(Stage s, const FrameArgs& a, std::size_t b0, std::size_t b1) {
    runStage<true>(s, a, b0, b1);
}
void runStageBaseline(Stage s, const FrameArgs& a, std::size_t b0, std::size_t b1) { runStage<false>(s, a, b0, b1); }

// Lanes 4k to 4k + 3 of x, y and z as 4 rows of smoothed positions (x y z and a spare,
// which takes z again: nothing reads it): two 2-source permutes.
template <int k>
__attribute__((target("arch=x86-64-v4"), always_inline)) inline __m512 interleavedRows(__m512 x, __m512 y, __m512 z) {
    constexpr int p = 4 * k;
    const __m512 xy =
        __builtin_shufflevector(x, y, p, 16 + p, 0, 0, p + 1, 17 + p, 0, 0, p + 2, 18 + p, 0, 0, p + 3, 19 + p, 0, 0);
    return __builtin_shufflevector(xy, z, 0, 1, 16 + p, 16 + p, 4, 5, 17 + p, 17 + p, 8, 9, 18 + p, 18 + p, 12, 13, 19 + p,
                                   19 + p);
}

// The blend on AVX-512 when the joints fit one 32-entry table row: each of the 12 rows
// lives in two registers for the whole call, and a lane's entry is a register permute by
// its joint index instead of a gather from memory (the LBS kernel's trick; its own code is
// not shared with this file). table32: row e's joint j at e * 32 + j.
__attribute__((target("arch=x86-64-v4"))) void blendPermute32(const FrameArgs& a, const float* table32, std::size_t b0,
                                                              std::size_t b1) {
    __m512 lo[12], hi[12];
    for (int e = 0; e < 12; ++e) lo[e] = _mm512_loadu_ps(table32 + 32 * e), hi[e] = _mm512_loadu_ps(table32 + 32 * e + 16);
    for (std::size_t b = b0; b < b1; ++b) {
        __m512 x = _mm512_setzero_ps(), y = _mm512_setzero_ps(), z = _mm512_setzero_ps();
        for (std::uint32_t r = a.blendRow[b]; r < a.blendRow[b + 1]; ++r) {
            const std::size_t o = std::size_t(r) * kLanes;
            const __m512i j = _mm512_loadu_si512(a.blendJoint + o);
            const __m512 px = _mm512_loadu_ps(a.ux + o), py = _mm512_loadu_ps(a.uy + o), pz = _mm512_loadu_ps(a.uz + o),
                         pw = _mm512_loadu_ps(a.uw + o);
            __m512 m[12];  // (a lambda would not inherit this function's target)
            for (int e = 0; e < 12; ++e) m[e] = _mm512_permutex2var_ps(lo[e], j, hi[e]);
            x = _mm512_fmadd_ps(m[0], px, _mm512_fmadd_ps(m[3], py, _mm512_fmadd_ps(m[6], pz, _mm512_fmadd_ps(m[9], pw, x))));
            y = _mm512_fmadd_ps(m[1], px, _mm512_fmadd_ps(m[4], py, _mm512_fmadd_ps(m[7], pz, _mm512_fmadd_ps(m[10], pw, y))));
            z = _mm512_fmadd_ps(m[2], px, _mm512_fmadd_ps(m[5], py, _mm512_fmadd_ps(m[8], pz, _mm512_fmadd_ps(m[11], pw, z))));
        }
        const std::size_t o = b * kLanes;
        if (a.blendRun[b]) {  // 16 consecutive welded vertices: their rows in 4 vector stores
            float* out = a.s + 4 * std::size_t(a.blendVertex[o]);
            _mm512_storeu_ps(out, interleavedRows<0>(x, y, z));
            _mm512_storeu_ps(out + 16, interleavedRows<1>(x, y, z));
            _mm512_storeu_ps(out + 32, interleavedRows<2>(x, y, z));
            _mm512_storeu_ps(out + 48, interleavedRows<3>(x, y, z));
            continue;
        }
        alignas(64) float xs[kLanes], ys[kLanes], zs[kLanes];
        _mm512_store_ps(xs, x), _mm512_store_ps(ys, y), _mm512_store_ps(zs, z);
        for (int l = 0; l < kLanes; ++l) {
            const int w = a.blendVertex[o + l];
            a.s[4 * w] = xs[l], a.s[4 * w + 1] = ys[l], a.s[4 * w + 2] = zs[l];
        }
    }
}

StageFn stageFor(SimdLevel level) {
    if (level == SimdLevel::Best || !simdLevelSupported(level)) level = bestSimdLevel();
    // x86-64-v4 asks for AVX-512 F, VL, BW, DQ and CD; v3 for AVX2, FMA, BMI and the like.
    if (level == SimdLevel::Avx512 && __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw") &&
        __builtin_cpu_supports("avx512dq"))
        return runStageAvx512;
    if (level != SimdLevel::Sse2 && simdLevelSupported(SimdLevel::Avx2) && __builtin_cpu_supports("bmi2"))
        return runStageAvx2;
    return runStageBaseline;
}

// A welded vertex's fan as chains for frameBlock: `pairs` are its triangles' other two
// corners in the triangle's order (a triangle (w, a, b) is the pair (a, b)); the result
// is a sequence, read as a cycle, in which every pair appears once as two consecutive
// entries and every other two consecutive entries involve `self` (whose offset from itself
// is zero, so their cross product adds nothing). A closed manifold fan is its ring once
// round; open fans, fans with flipped triangles and non-manifold ones become several
// chains, `self` between them and at the end. The sequence starts with `first` (the
// tangent's neighbor).
std::vector<std::int32_t> fanChains(std::int32_t self, std::int32_t first, std::vector<std::array<std::int32_t, 2>> pairs) {
    std::vector<std::int32_t> out{first};
    auto take = [&](std::size_t k) {
        const std::int32_t end = pairs[k][1];
        pairs.erase(pairs.begin() + std::ptrdiff_t(k));
        return end;
    };
    auto startingAt = [&](std::int32_t a) {
        for (std::size_t k = 0; k < pairs.size(); ++k)
            if (pairs[k][0] == a) return k;
        return pairs.size();
    };
    std::int32_t last = first;
    if (startingAt(first) == pairs.size()) out.push_back(last = self);
    while (!pairs.empty()) {
        std::size_t k = startingAt(last);
        if (k == pairs.size()) {
            // A new chain, from a pair that no other pair leads into where there is one
            // (an open fan's end), so that chains are as long as they can be.
            k = 0;
            for (std::size_t c = 0; c < pairs.size(); ++c) {
                bool ledInto = false;
                for (const auto& q : pairs) ledInto |= q[1] == pairs[c][0];
                if (!ledInto) {
                    k = c;
                    break;
                }
            }
            if (last != self) out.push_back(self);
            out.push_back(pairs[k][0]);
        }
        out.push_back(last = take(k));
    }
    // frameBlock closes every sequence from its last entry back to its first: a sequence
    // that came back to its first entry (a closed fan) leaves that entry out, one row fewer
    // a vertex; any other ends on `self`, whose zero offset closes nothing.
    if (out.size() > 1 && out.back() == out.front() && out.front() != self) out.pop_back();
    else if (out.back() != self) out.push_back(self);
    return out;
}

// Whether 16 lanes' indices are consecutive.
bool isRun(const std::int32_t* lane) {
    for (int l = 1; l < kLanes; ++l)
        if (lane[l] != lane[0] + l) return false;
    return true;
}

// One entry of u: a joint and its 4-vector (double while it is built).
struct FoldEntry {
    std::uint32_t vertex;
    double x, y, z, w;
};

}  // namespace

FoldedDeltaMush::FoldedDeltaMush(std::shared_ptr<const DeltaMush> mush, const Mesh& mesh, const SkinWeights& weights,
                                 float prune, ThreadPool* poolOption)
    : mush_(std::move(mush)) {
    const DeltaMush& d = *mush_;
    const std::size_t n = d.welded_.size(), wn = d.offsets_.size() - 1;
    if (mesh.positions.size() != n || static_cast<std::size_t>(weights.vertexCount()) != n)
        throw std::invalid_argument("folded delta mush: " + std::to_string(mesh.positions.size()) + " positions and " +
                                    std::to_string(weights.vertexCount()) + " weight rows for " + std::to_string(n) +
                                    " vertices");
    weldedCount_ = wn;
    jointCount_ = 1;
    for (std::uint32_t j : weights.joints) jointCount_ = std::max(jointCount_, static_cast<int>(j) + 1);

    // u_j for each joint j: its weighted rest positions, smoothed N times, one joint at a
    // time (the smoothing is linear, so the joints never mix) over the region the N passes
    // can reach from the joint's own vertices.
    std::vector<std::vector<FoldEntry>> perJoint(static_cast<std::size_t>(jointCount_));
    std::atomic<int> nextJoint{0};
    ThreadPool& pool = poolOption ? *poolOption : ThreadPool::shared();
    const int iterations = d.options_.iterations;
    const double step = d.options_.step;
    pool.run(pool.threadCount(), [&](int) {
        std::vector<double> f(4 * wn), g(4 * wn);
        std::vector<std::uint8_t> inRegion(wn);
        std::vector<std::uint32_t> region, grown;
        for (int j; (j = nextJoint.fetch_add(1)) < jointCount_;) {
            std::fill(f.begin(), f.end(), 0.0);
            std::fill(inRegion.begin(), inRegion.end(), 0);
            region.clear();
            for (std::size_t w = 0; w < wn; ++w) {
                const std::uint32_t v = d.representative_[w];
                for (auto i = weights.offsets[v]; i < weights.offsets[v + 1]; ++i)
                    if (weights.joints[i] == std::uint32_t(j) && weights.weights[i] != 0.0f) {
                        const double wt = weights.weights[i];
                        for (int c = 0; c < 3; ++c) f[4 * w + c] = wt * mesh.positions[v][c];
                        f[4 * w + 3] = wt;
                        inRegion[w] = 1;
                        region.push_back(static_cast<std::uint32_t>(w));
                    }
            }
            if (region.empty()) continue;
            for (int it = 0; it < iterations; ++it) {
                // The region grows by one ring a pass: what this pass can make non-zero.
                grown.clear();
                for (std::uint32_t w : region)
                    for (std::uint32_t k = d.offsets_[w]; k < d.offsets_[w + 1]; ++k)
                        if (!inRegion[d.neighbors_[k]]) {
                            inRegion[d.neighbors_[k]] = 1;
                            grown.push_back(d.neighbors_[k]);
                        }
                region.insert(region.end(), grown.begin(), grown.end());
                for (std::uint32_t w : region) {
                    const std::uint32_t k0 = d.offsets_[w], k1 = d.offsets_[w + 1];
                    double s[4] = {0, 0, 0, 0};
                    for (std::uint32_t k = k0; k < k1; ++k)
                        for (int c = 0; c < 4; ++c) s[c] += f[4 * std::size_t(d.neighbors_[k]) + c];
                    for (int c = 0; c < 4; ++c) {
                        const double self = f[4 * std::size_t(w) + c];
                        g[4 * std::size_t(w) + c] = k1 == k0 ? self : self + (step / double(k1 - k0) * s[c] - step * self);
                    }
                }
                for (std::uint32_t w : region)
                    for (int c = 0; c < 4; ++c) f[4 * std::size_t(w) + c] = g[4 * std::size_t(w) + c];
            }
            auto& out = perJoint[static_cast<std::size_t>(j)];
            for (std::uint32_t w : region) {
                const double* e = &f[4 * std::size_t(w)];
                if (e[0] != 0 || e[1] != 0 || e[2] != 0 || e[3] != 0) out.push_back({w, e[0], e[1], e[2], e[3]});
            }
        }
    });

    // Per welded vertex: its entries, the tiny ones folded into the heaviest.
    struct Kept {
        std::int32_t joint;
        double x, y, z, w;
    };
    std::vector<std::vector<Kept>> rows(wn);
    for (int j = 0; j < jointCount_; ++j)
        for (const FoldEntry& e : perJoint[static_cast<std::size_t>(j)]) rows[e.vertex].push_back({j, e.x, e.y, e.z, e.w});
    // A vertex keeps its own influences whatever their size (so that without smoothing it
    // is LBS exactly); what smoothing brought in from its neighbors may be pruned.
    auto ownInfluence = [&](std::size_t w, std::int32_t joint) {
        const std::uint32_t v = d.representative_[w];
        for (auto i = weights.offsets[v]; i < weights.offsets[v + 1]; ++i)
            if (weights.joints[i] == std::uint32_t(joint) && weights.weights[i] != 0.0f) return true;
        return false;
    };
    for (std::size_t w = 0; w < wn; ++w) {
        auto& row = rows[w];
        if (row.empty()) continue;
        std::sort(row.begin(), row.end(), [](const Kept& p, const Kept& q) { return std::abs(p.w) > std::abs(q.w); });
        const double least = std::abs(row[0].w) * prune;
        std::vector<Kept> kept{row[0]};
        for (std::size_t r = 1; r < row.size(); ++r) {
            if (std::abs(row[r].w) >= least || ownInfluence(w, row[r].joint)) {
                kept.push_back(row[r]);
                continue;
            }
            kept[0].x += row[r].x, kept[0].y += row[r].y, kept[0].z += row[r].z, kept[0].w += row[r].w;
        }
        row = std::move(kept);
    }
    // Blocks of vertices with as many entries, so that a block pads little: the vertices of
    // each window in order of their entry count, each lane writing its own vertex's result.
    std::vector<std::int32_t> order(wn);
    for (std::size_t w = 0; w < wn; ++w) order[w] = static_cast<std::int32_t>(w);
    for (std::size_t w0 = 0; w0 < wn; w0 += kSortWindow)
        std::stable_sort(order.begin() + w0, order.begin() + std::min(wn, w0 + kSortWindow),
                         [&](std::int32_t p, std::int32_t q) { return rows[p].size() > rows[q].size(); });
    const std::size_t weldedBlocks = blocksOf(wn);
    smoothedSize_ = blocksOf(wn + 1) * kLanes;  // room for the spare slot that padding lanes write
    blendVertex_.assign(weldedBlocks * kLanes, static_cast<std::int32_t>(wn));
    blendRow_.assign(1, 0);
    for (std::size_t b = 0; b < weldedBlocks; ++b) {
        const std::size_t l0 = b * kLanes, l1 = std::min(wn, (b + 1) * kLanes);
        std::size_t widest = 0;
        for (std::size_t i = l0; i < l1; ++i) widest = std::max(widest, rows[order[i]].size());
        const std::size_t first = blendRow_.back();
        blendRow_.push_back(static_cast<std::uint32_t>(first + widest));
        for (auto* v : {&ux_, &uy_, &uz_, &uw_}) v->resize((first + widest) * kLanes, 0.0f);
        blendJoint_.resize((first + widest) * kLanes, 0);
        for (std::size_t i = l0; i < l1; ++i) {
            blendVertex_[i] = order[i];
            for (std::size_t r = 0; r < rows[order[i]].size(); ++r) {
                const std::size_t o = (first + r) * kLanes + (i - l0);
                const Kept& e = rows[order[i]][r];
                blendJoint_[o] = e.joint;
                ux_[o] = float(e.x), uy_[o] = float(e.y), uz_[o] = float(e.z), uw_[o] = float(e.w);
            }
        }
    }

    blendRun_.assign(weldedBlocks, 0);
    for (std::size_t b = 0; b < weldedBlocks; ++b) blendRun_[b] = isRun(&blendVertex_[b * kLanes]);

    // The smoothed rest mesh as the blend itself computes it (identity transforms), so that
    // the rest pose gives the rest mesh back to float rounding of the rest positions, not
    // of ten smoothing passes; its frames and each vertex's delta and normal in them.
    std::vector<float> identity(12 * std::size_t(jointCount_), 0.0f), smoothedRest(4 * smoothedSize_);
    for (int e : {0, 4, 8}) std::fill_n(identity.begin() + e * std::size_t(jointCount_), jointCount_, 1.0f);
    FrameArgs blend{};
    blend.blendRow = blendRow_.data();
    blend.blendVertex = blendVertex_.data();
    blend.blendJoint = blendJoint_.data();
    blend.ux = ux_.data(), blend.uy = uy_.data(), blend.uz = uz_.data(), blend.uw = uw_.data();
    blend.table = identity.data();
    blend.joints = jointCount_;
    blend.s = smoothedRest.data();
    runStageBaseline(Stage::Blend, blend, 0, weldedBlocks);
    // Already DeltaMush's layout (x y z and a spare per welded vertex), as frameAt reads it.
    const std::vector<float>& p = smoothedRest;
    restFrames_.resize(wn);
    for (std::size_t w = 0; w < wn; ++w) restFrames_[w] = d.frameAt(p, static_cast<std::uint32_t>(w));
    std::vector<Vec3> restNormals;
    vertexNormals(mesh.positions, mesh.triangles, restNormals);

    // Each welded vertex's fan as chains of its neighbors (fanChains).
    std::vector<std::vector<std::int32_t>> chains(wn);
    for (std::size_t w = 0; w < wn; ++w) {
        std::vector<std::array<std::int32_t, 2>> pairs;
        for (std::uint32_t k = d.fanOffsets_[w]; k < d.fanOffsets_[w + 1]; ++k) {
            const auto& t = d.triangles_[d.fanTriangles_[k]];
            const int c = t[0] == w ? 0 : t[1] == w ? 1 : 2;
            pairs.push_back({std::int32_t(t[(c + 1) % 3]), std::int32_t(t[(c + 2) % 3])});
        }
        const auto self = static_cast<std::int32_t>(w);
        chains[w] = fanChains(self, d.offsets_[w + 1] > d.offsets_[w] ? std::int32_t(d.neighbors_[d.offsets_[w]]) : self,
                              std::move(pairs));
    }

    // Vertices in slots: within each window, sorted by chain length, so that a block's ring
    // rows pad little. Per slot: its vertex, welded vertex, chains, delta, normal.
    auto fanSize = [&](std::size_t v) { return static_cast<std::uint32_t>(chains[d.welded_[v]].size()); };
    const std::size_t vertexBlocks = blocksOf(n), paddedVertices = vertexBlocks * kLanes;
    slotVertex_.assign(paddedVertices, 0);
    for (std::size_t v = 0; v < n; ++v) slotVertex_[v] = static_cast<std::int32_t>(v);
    for (std::size_t s0 = 0; s0 < n; s0 += kSortWindow)
        std::stable_sort(slotVertex_.begin() + s0, slotVertex_.begin() + std::min(n, s0 + kSortWindow),
                         [&](std::int32_t u, std::int32_t v) { return fanSize(u) > fanSize(v); });
    vertexWelded_.assign(paddedVertices, 0);
    for (auto* v : {&dx_, &dy_, &dz_, &nx_, &ny_, &nz_}) v->assign(paddedVertices, 0.0f);
    for (std::size_t s = 0; s < n; ++s) {
        const std::size_t v = std::size_t(slotVertex_[s]);
        const std::uint32_t w = d.welded_[v];
        vertexWelded_[s] = static_cast<std::int32_t>(w);
        const DeltaMush::Frame& f = restFrames_[w];
        const Vec3 delta = mesh.positions[v] - Vec3(p[4 * w], p[4 * w + 1], p[4 * w + 2]);
        dx_[s] = f.tangent.dot(delta), dy_[s] = f.bitangent.dot(delta), dz_[s] = f.normal.dot(delta);
        const Vec3& rn = restNormals[v];
        nx_[s] = f.tangent.dot(rn), ny_[s] = f.bitangent.dot(rn), nz_[s] = f.normal.dot(rn);
    }
    // Padding rows repeat the lane's last entry (the same offset twice adds nothing and
    // leaves the closing pair as it was); padding lanes are welded vertex 0's slot 0
    // (vertexWelded_ 0, ring 0).
    ringRow_.assign(1, 0);
    for (std::size_t b = 0; b < vertexBlocks; ++b) {
        std::uint32_t widest = 1;
        for (std::size_t s = b * kLanes; s < std::min(n, (b + 1) * kLanes); ++s)
            widest = std::max(widest, fanSize(std::size_t(slotVertex_[s])));
        const std::size_t first = ringRow_.back();
        ringRow_.push_back(static_cast<std::uint32_t>(first + widest));
        ring_.resize((first + widest) * kLanes, 0);
        for (std::size_t s = b * kLanes; s < std::min(n, (b + 1) * kLanes); ++s) {
            const std::uint32_t w = d.welded_[std::size_t(slotVertex_[s])];
            const auto& chain = chains[w];
            for (std::size_t r = 0; r < widest; ++r)
                ring_[(first + r) * kLanes + (s - b * kLanes)] = chain[std::min(r, chain.size() - 1)];
        }
    }
    runBlock_.assign(vertexBlocks, 0);
    for (std::size_t b = 0; b < vertexBlocks; ++b) {
        bool run = (b + 1) * kLanes <= n && isRun(&slotVertex_[b * kLanes]) && isRun(&vertexWelded_[b * kLanes]);
        for (std::uint32_t r = ringRow_[b]; run && r < ringRow_[b + 1]; ++r) run = isRun(&ring_[std::size_t(r) * kLanes]);
        runBlock_[b] = run;
    }

    // The blend blocks each vertex block reads (its welded vertices' windows), for the
    // banded apply.
    const std::size_t blendBlocks = blendRow_.size() - 1;
    blendLowest_.assign(vertexBlocks, 0);
    blendNeeded_.assign(vertexBlocks, 0);
    blendFar_.assign(vertexBlocks, 0);
    std::size_t needed = 0, farBlocks = 0;
    for (std::size_t b = 0; b < vertexBlocks; ++b) {
        std::size_t lo = wn, hi = 0;
        auto read = [&](const std::int32_t* lane) {
            for (int l = 0; l < kLanes; ++l) lo = std::min<std::size_t>(lo, lane[l]), hi = std::max<std::size_t>(hi, lane[l]);
        };
        read(&vertexWelded_[b * kLanes]);
        for (std::uint32_t r = ringRow_[b]; r < ringRow_[b + 1]; ++r) read(&ring_[std::size_t(r) * kLanes]);
        blendLowest_[b] = static_cast<std::uint32_t>(lo / kSortWindow * kWindowBlocks);
        const std::size_t highest = std::min(blendBlocks, (hi / kSortWindow + 1) * kWindowBlocks);
        blendFar_[b] = highest - blendLowest_[b] > kBandedSpan;
        farBlocks += blendFar_[b];
        if (!blendFar_[b]) needed = std::max(needed, highest);
        blendNeeded_[b] = static_cast<std::uint32_t>(needed);
    }
    banded_ = farBlocks <= vertexBlocks / kFarBlocksPerBlock;
}

double FoldedDeltaMush::runBlockShare() const {
    std::size_t runs = 0;
    for (std::uint8_t r : runBlock_) runs += r;
    return runBlock_.empty() ? 0.0 : double(runs) / double(runBlock_.size());
}

double FoldedDeltaMush::meanEntries() const {
    std::size_t entries = 0;
    for (float w : uw_) entries += w != 0.0f;
    return weldedCount_ ? double(entries) / double(weldedCount_) : 0.0;
}

void FoldedDeltaMush::apply(std::span<const Affine> m, std::span<Vec3> positions, std::span<Vec3> normals,
                            std::span<const Vec3> restOffsets, const SkinOptions& options) const {
    const std::size_t n = vertexWelded_.empty() ? 0 : mush_->welded_.size();
    if (m.size() < static_cast<std::size_t>(jointCount_) || positions.size() != n ||
        (!normals.empty() && normals.size() != n) || (!restOffsets.empty() && restOffsets.size() != n))
        throw std::invalid_argument("delta mush: " + std::to_string(m.size()) + " transforms for " +
                                    std::to_string(jointCount_) + " joints, spans of " + std::to_string(positions.size()) +
                                    ", " + std::to_string(normals.size()) + " and " + std::to_string(restOffsets.size()) +
                                    " for " + std::to_string(n) + " vertices");
    if (n == 0) return;
    // Reused: no allocation per frame once warm. (Named through references: a lambda
    // running on a worker would otherwise see that thread's own thread_local copies.)
    thread_local std::vector<float> tableBuffer, smoothedBuffer, deltaBuffer;
    std::vector<float>& table = tableBuffer;
    std::vector<float>& smoothed = smoothedBuffer;
    const int J = jointCount_;
    table.resize(12 * std::size_t(J));
    for (int j = 0; j < J; ++j) {
        const auto l = m[j].linear();
        const auto t = m[j].translation();
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) table[(3 * c + r) * std::size_t(J) + j] = l(r, c);
        for (int r = 0; r < 3; ++r) table[(9 + r) * std::size_t(J) + j] = t(r);
    }
    const std::size_t weldedPadded = smoothedSize_;
    smoothed.resize(4 * weldedPadded);

    FrameArgs a{};
    a.blendRow = blendRow_.data();
    a.blendVertex = blendVertex_.data();
    a.blendRun = blendRun_.data();
    a.blendJoint = blendJoint_.data();
    a.ux = ux_.data(), a.uy = uy_.data(), a.uz = uz_.data(), a.uw = uw_.data();
    a.table = table.data();
    a.joints = J;
    a.s = smoothed.data();
    a.vertexWelded = vertexWelded_.data();
    a.slotVertex = slotVertex_.data();
    a.ringRow = ringRow_.data(), a.ring = ring_.data(), a.runBlock = runBlock_.data();
    a.dx = dx_.data(), a.dy = dy_.data(), a.dz = dz_.data();
    a.mx = nx_.data(), a.my = ny_.data(), a.mz = nz_.data();
    a.vertexCount = n;
    a.outPositions = positions.data()->data();
    a.outNormals = normals.empty() ? nullptr : normals.data()->data();
    if (!restOffsets.empty()) {
        // Corrected rest positions (pose-space deformation): their offsets, taken into the
        // smoothed rest frames, ride along with the deltas.
        std::vector<float>& delta = deltaBuffer;
        const std::size_t padded = dx_.size();
        delta.assign(3 * padded, 0.0f);
        for (std::size_t s = 0; s < n; ++s) {
            const std::size_t v = std::size_t(slotVertex_[s]);
            const DeltaMush::Frame& r = restFrames_[mush_->welded_[v]];
            const Vec3& o = restOffsets[v];
            delta[s] = dx_[s] + r.tangent.dot(o);
            delta[padded + s] = dy_[s] + r.bitangent.dot(o);
            delta[2 * padded + s] = dz_[s] + r.normal.dot(o);
        }
        a.dx = delta.data(), a.dy = a.dx + padded, a.dz = a.dy + padded;
    }

    static_assert(sizeof(Vec3) == 3 * sizeof(float), "outputs are written as packed x y z");
    const StageFn run = stageFor(options.simd);
    thread_local std::vector<float> table32Buffer;
    std::vector<float>& table32 = table32Buffer;
    BlockRange blend = [&](std::size_t b0, std::size_t b1) { run(Stage::Blend, a, b0, b1); };
    if (run == runStageAvx512 && J <= 32) {
        table32.assign(12 * 32, 0.0f);
        for (int e = 0; e < 12; ++e) std::copy_n(table.begin() + e * std::size_t(J), J, table32.begin() + 32 * e);
        blend = [&](std::size_t b0, std::size_t b1) { blendPermute32(a, table32.data(), b0, b1); };
    }
    const BlockRange frames = [&](std::size_t b0, std::size_t b1) { run(Stage::Frames, a, b0, b1); };
    if (banded_) return runBanded(options, {blendLowest_, blendNeeded_, blendFar_, blendRow_.size() - 1}, blend, frames);
    parallelBlocks(options, blocksOf(weldedCount_), blend);
    parallelBlocks(options, blocksOf(n), frames);
}

std::shared_ptr<const FoldedDeltaMush> foldedDeltaMush(const Character& c) {
    return c.derived.get<FoldedDeltaMush>("delta mush, folded", [&] {
        return std::make_shared<const FoldedDeltaMush>(deltaMush(c), c.mesh, c.weights);
    });
}

}  // namespace marionette
