// The skinning kernels, written once over a SIMD "lane set" type S and instantiated by each
// kernels_<isa>.cpp with its own S. Included only by those files.
//
// Everything here has internal linkage (anonymous namespace) on purpose: each instruction
// set's file gets its own copy, so no AVX-512 code can leak into another translation unit.
//
// S provides: W (lanes), V (float lanes), I (int lanes), load/store/loadi, set1, zero, add, sub,
// mul, fma(a, b, c) = a*b + c, flipSignWhereNegative(w, d) = d < 0 ? -w : w,
// invSqrtOrZero(x) = x > 0 ? 1/sqrt(x) : 0, and store3(out, n, x, y, z) which writes n
// vertices as interleaved x y z (and optionally scatter3, see storeSlots below). A fetch
// policy F is made once per influence row from its joint indices, F fetch(args, idx), and then gives fetch.get(row) = row[idx[lane]] for
// each of the table's rows.
//
// Choices made once per call (never per vertex): the method, positions only or with
// normals, and the fetch policy (a register permute when the joints fit, a gather
// otherwise). The influence count is per block: the loop runs to the block's widest vertex,
// or, for LBS, over the block's palette where it has one (one test per block).
#pragma once

#include "core/skinning/kernels/kernel_args.hpp"

namespace {

using marionette::skinning_detail::KernelArgs;
using marionette::skinning_detail::kBlock;

// Writes the n lanes' results of slots [firstSlot, firstSlot + n) as x y z triples: in one
// piece in mesh order, else each to its vertex's place. S may provide its own scatter3;
// the generic one interleaves into a staging block (store3) and copies 12 bytes a vertex.
template <class S>
inline void storeSlots(const KernelArgs& a, float* out, std::size_t firstSlot, int n, typename S::V x, typename S::V y,
                       typename S::V z) {
    if (!a.vertexOfSlot) {
        S::store3(out + firstSlot * 3, n, x, y, z);
        return;
    }
    const std::int32_t* vertex = a.vertexOfSlot + firstSlot;
    if constexpr (requires { S::scatter3(out, vertex, n, x, y, z); }) {
        S::scatter3(out, vertex, n, x, y, z);
    } else {
        float staged[3 * S::W];
        S::store3(staged, n, x, y, z);
        for (int l = 0; l < n; ++l) {
            float* to = out + 3 * static_cast<std::size_t>(vertex[l]);
            to[0] = staged[3 * l];
            to[1] = staged[3 * l + 1];
            to[2] = staged[3 * l + 2];
        }
    }
}

// Asks for block b's inputs (rest positions, normals, its rows or palette) and its output
// lines (for writing) to be brought into the caches, a.prefetchBlocks blocks ahead of the one
// being skinned, for data that do not stay in the last-level cache between calls
// (fast_skinning.cpp decides). A block's 16 x y z rows are 192 bytes: 3 cache lines, or 4
// where the array is not 64-byte aligned (so the last byte is asked for too). Always inlined:
// a prefetch has no visible effect, so GCC deletes a call to a function that only prefetches.
[[gnu::always_inline]] inline void prefetchRange(const void* p, std::size_t bytes) {
    const char* c = static_cast<const char*>(p);
    for (std::size_t i = 0; i < bytes; i += 64) __builtin_prefetch(c + i, 0, 3);
    __builtin_prefetch(c + bytes - 1, 0, 3);
}
[[gnu::always_inline]] inline void prefetchRangeForWrite(void* p, std::size_t bytes) {
    char* c = static_cast<char*>(p);
    for (std::size_t i = 0; i < bytes; i += 64) __builtin_prefetch(c + i, 1, 3);
    __builtin_prefetch(c + bytes - 1, 1, 3);
}
[[gnu::always_inline]] inline void prefetchLinearBlendBlock(const KernelArgs& a, std::size_t b) {
    constexpr std::size_t rowBytes = kBlock * sizeof(float);
    prefetchRange(a.bindPositions + b * 3 * kBlock, 3 * rowBytes);
    if (a.bindNormals) prefetchRange(a.bindNormals + b * 3 * kBlock, 3 * rowBytes);
    const std::size_t p0 = a.paletteRow ? a.paletteRow[b] : 0, p1 = a.paletteRow ? a.paletteRow[b + 1] : 0;
    if (p0 != p1) {
        prefetchRange(a.paletteWeights + p0 * kBlock, (p1 - p0) * rowBytes);
    } else {
        const std::size_t r0 = a.blockRow[b], r1 = a.blockRow[b + 1];
        prefetchRange(a.joints + r0 * kBlock, (r1 - r0) * rowBytes);
        prefetchRange(a.weights + r0 * kBlock, (r1 - r0) * rowBytes);
    }
    if (!a.vertexOfSlot) {
        prefetchRangeForWrite(a.outPositions + b * 3 * kBlock, 3 * rowBytes);
        if (a.outNormals) prefetchRangeForWrite(a.outNormals + b * 3 * kBlock, 3 * rowBytes);
    }
}

// LBS: blend the 3x4 matrices, then transform the bind position (and the normal by the
// blended linear part, renormalized).
template <class S, class F, bool kNormals>
void linearBlendBlocks(const KernelArgs& a, std::size_t b0, std::size_t b1) {
    using V = typename S::V;
    const float* table = a.table;
    const std::size_t stride = static_cast<std::size_t>(a.tableStride);
    const std::size_t blocks = (a.vertexCount + kBlock - 1) / kBlock;
    for (std::size_t b = b0; b < b1; ++b) {
        if (a.prefetchBlocks && b + a.prefetchBlocks < blocks) prefetchLinearBlendBlock(a, b + a.prefetchBlocks);
        const std::size_t r0 = a.blockRow[b], r1 = a.blockRow[b + 1];
        const std::size_t p0 = a.paletteRow ? a.paletteRow[b] : 0, p1 = a.paletteRow ? a.paletteRow[b + 1] : 0;
        const std::size_t firstVertex = b * kBlock;
        for (int s = 0; s < kBlock; s += S::W) {
            if (firstVertex + s >= a.vertexCount) break;
            V m[12];
            for (V& e : m) e = S::zero();
            if (p0 != p1) {
                // The block's palette: every lane blends each palette joint's matrix, broadcast,
                // by its own weight (0 where the lane's vertex does not use that joint).
                // The joint's 12 elements are neighbours in jointMatrices: constant offsets.
                for (std::size_t p = p0; p < p1; ++p) {
                    const V w = S::load(a.paletteWeights + p * kBlock + s);
                    const float* col = a.jointMatrices + 16 * static_cast<std::size_t>(a.paletteJoints[p]);
                    for (int e = 0; e < 12; ++e) m[e] = S::fma(w, S::set1(col[e]), m[e]);
                }
            } else if constexpr (requires { F::kBlendsWholeMatrices; }) {
                // Rows without a palette, where the fetch policy reads them as whole matrices
                // (AVX-512 and AVX2 past their permutes: kernel_args.hpp).
                F::blendWholeMatrices(a, r0, r1, s, m);
            } else {
                for (std::size_t r = r0; r < r1; ++r) {
                    const F fetch(a, S::loadi(a.joints + r * kBlock + s));
                    const V w = S::load(a.weights + r * kBlock + s);
                    for (int e = 0; e < 12; ++e) m[e] = S::fma(w, fetch.get(table + e * stride), m[e]);
                }
            }
            const float* p = a.bindPositions + b * 3 * kBlock + s;
            const V x = S::load(p), y = S::load(p + kBlock), z = S::load(p + 2 * kBlock);
            const V px = S::fma(m[0], x, S::fma(m[3], y, S::fma(m[6], z, m[9])));
            const V py = S::fma(m[1], x, S::fma(m[4], y, S::fma(m[7], z, m[10])));
            const V pz = S::fma(m[2], x, S::fma(m[5], y, S::fma(m[8], z, m[11])));
            const std::size_t left = a.vertexCount - (firstVertex + s);
            const int n = left < static_cast<std::size_t>(S::W) ? static_cast<int>(left) : S::W;
            storeSlots<S>(a, a.outPositions, firstVertex + s, n, px, py, pz);
            if constexpr (kNormals) {
                const float* q = a.bindNormals + b * 3 * kBlock + s;
                const V nx0 = S::load(q), ny0 = S::load(q + kBlock), nz0 = S::load(q + 2 * kBlock);
                const V nx = S::fma(m[0], nx0, S::fma(m[3], ny0, S::mul(m[6], nz0)));
                const V ny = S::fma(m[1], nx0, S::fma(m[4], ny0, S::mul(m[7], nz0)));
                const V nz = S::fma(m[2], nx0, S::fma(m[5], ny0, S::mul(m[8], nz0)));
                const V inv = S::invSqrtOrZero(S::fma(nx, nx, S::fma(ny, ny, S::mul(nz, nz))));
                storeSlots<S>(a, a.outNormals, firstVertex + s, n, S::mul(nx, inv), S::mul(ny, inv), S::mul(nz, inv));
            }
        }
    }
}

// a x b, per lane.
template <class S>
inline void cross(typename S::V ax, typename S::V ay, typename S::V az, typename S::V bx, typename S::V by,
                  typename S::V bz, typename S::V& cx, typename S::V& cy, typename S::V& cz) {
    cx = S::sub(S::mul(ay, bz), S::mul(az, by));
    cy = S::sub(S::mul(az, bx), S::mul(ax, bz));
    cz = S::sub(S::mul(ax, by), S::mul(ay, bx));
}

// DQS (Kavan et al. 2007): blend the joints' unit dual quaternions, each sign-flipped to
// the hemisphere of the vertex's first (heaviest) influence (the antipodality fix),
// normalize, and apply the rigid transform it stands for.
template <class S, class F, bool kNormals>
void dualQuaternionBlocks(const KernelArgs& a, std::size_t b0, std::size_t b1) {
    using V = typename S::V;
    const float* table = a.table;
    const std::size_t stride = static_cast<std::size_t>(a.tableStride);
    for (std::size_t b = b0; b < b1; ++b) {
        const std::size_t r0 = a.blockRow[b], r1 = a.blockRow[b + 1];
        const std::size_t firstVertex = b * kBlock;
        for (int s = 0; s < kBlock; s += S::W) {
            if (firstVertex + s >= a.vertexCount) break;
            V q[8];
            for (V& e : q) e = S::zero();
            V pivot[4];
            for (V& e : pivot) e = S::zero();
            for (std::size_t r = r0; r < r1; ++r) {
                const F fetch(a, S::loadi(a.joints + r * kBlock + s));
                V w = S::load(a.weights + r * kBlock + s);
                V d[8];
                for (int e = 0; e < 8; ++e) d[e] = fetch.get(table + e * stride);
                if (r == r0) {
                    for (int e = 0; e < 4; ++e) pivot[e] = d[e];
                } else {
                    const V dot = S::fma(d[0], pivot[0], S::fma(d[1], pivot[1], S::fma(d[2], pivot[2], S::mul(d[3], pivot[3]))));
                    w = S::flipSignWhereNegative(w, dot);
                }
                for (int e = 0; e < 8; ++e) q[e] = S::fma(w, d[e], q[e]);
            }
            // Normalize by the real part's length (the dual part scales with it).
            const V inv = S::invSqrtOrZero(S::fma(q[0], q[0], S::fma(q[1], q[1], S::fma(q[2], q[2], S::mul(q[3], q[3])))));
            for (V& e : q) e = S::mul(e, inv);
            const V rw = q[0], rx = q[1], ry = q[2], rz = q[3];
            const V dw = q[4], dx = q[5], dy = q[6], dz = q[7];
            // Translation t = 2 (rw d - dw r + r x d), vector parts.
            V cx, cy, cz;
            cross<S>(rx, ry, rz, dx, dy, dz, cx, cy, cz);
            const V two = S::set1(2.0f);
            const V tx = S::mul(two, S::add(S::sub(S::mul(rw, dx), S::mul(dw, rx)), cx));
            const V ty = S::mul(two, S::add(S::sub(S::mul(rw, dy), S::mul(dw, ry)), cy));
            const V tz = S::mul(two, S::add(S::sub(S::mul(rw, dz), S::mul(dw, rz)), cz));
            // Rotation: v' = v + 2 r x (r x v + rw v).
            auto rotate = [&](V vx, V vy, V vz, V& ox, V& oy, V& oz) {
                V ux, uy, uz;
                cross<S>(rx, ry, rz, vx, vy, vz, ux, uy, uz);
                ux = S::fma(rw, vx, ux);
                uy = S::fma(rw, vy, uy);
                uz = S::fma(rw, vz, uz);
                V wx, wy, wz;
                cross<S>(rx, ry, rz, ux, uy, uz, wx, wy, wz);
                ox = S::fma(two, wx, vx);
                oy = S::fma(two, wy, vy);
                oz = S::fma(two, wz, vz);
            };
            const float* p = a.bindPositions + b * 3 * kBlock + s;
            V px, py, pz;
            rotate(S::load(p), S::load(p + kBlock), S::load(p + 2 * kBlock), px, py, pz);
            const std::size_t left = a.vertexCount - (firstVertex + s);
            const int n = left < static_cast<std::size_t>(S::W) ? static_cast<int>(left) : S::W;
            storeSlots<S>(a, a.outPositions, firstVertex + s, n, S::add(px, tx), S::add(py, ty), S::add(pz, tz));
            if constexpr (kNormals) {
                // A unit quaternion's rotation keeps unit normals unit: no renormalization.
                const float* nq = a.bindNormals + b * 3 * kBlock + s;
                V nx, ny, nz;
                rotate(S::load(nq), S::load(nq + kBlock), S::load(nq + 2 * kBlock), nx, ny, nz);
                storeSlots<S>(a, a.outNormals, firstVertex + s, n, nx, ny, nz);
            }
        }
    }
}

// CoR's kernel has its own file, cor_kernel_body.inl, included after this one.
template <class S, class F, bool kNormals>
void centerOfRotationBlocks(const KernelArgs& a, std::size_t b0, std::size_t b1);

// Picks the instantiation for this call: method x normals, for one fetch policy.
template <class S, class F>
void skinBlocksWith(const KernelArgs& a, std::size_t b0, std::size_t b1) {
    using marionette::skinning_detail::KernelMethod;
    const bool normals = a.outNormals != nullptr;
    if (a.method == KernelMethod::LinearBlend) {
        if (normals) linearBlendBlocks<S, F, true>(a, b0, b1);
        else linearBlendBlocks<S, F, false>(a, b0, b1);
    } else if (a.method == KernelMethod::DualQuaternion) {
        if (normals) dualQuaternionBlocks<S, F, true>(a, b0, b1);
        else dualQuaternionBlocks<S, F, false>(a, b0, b1);
    } else {
        if (normals) centerOfRotationBlocks<S, F, true>(a, b0, b1);
        else centerOfRotationBlocks<S, F, false>(a, b0, b1);
    }
}

// STREAM's triad at this instruction set's width, for the memory floor (stream_triad.hpp):
// the kernels' own loads and stores, so the floor is what this CPU can stream at all.
template <class S>
void triadWith(float* a, const float* b, const float* c, float s, std::size_t n) {
    const typename S::V sv = S::set1(s);
    std::size_t i = 0;
    for (; i + S::W <= n; i += S::W) S::store(a + i, S::fma(sv, S::load(c + i), S::load(b + i)));
    for (; i < n; ++i) a[i] = b[i] + s * c[i];
}

}  // namespace
