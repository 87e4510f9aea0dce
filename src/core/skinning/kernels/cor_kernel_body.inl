// The CoR skinning kernel, written once over a SIMD lane set S like the kernels in
// kernel_body.inl (whose header comment says what S and the fetch policy F provide).
// Included only by the kernels_<isa>.cpp files, after kernel_body.inl, which declares
// centerOfRotationBlocks for its dispatcher. Its own file so that CoR's kernel and LBS's
// can be tuned apart.
#pragma once

#include "core/skinning/kernels/kernel_body.inl"

namespace {

// Optimized centers of rotation (Le and Hodgins 2016): the rotation is the blend of the
// joints' unit quaternions (sign-flipped to the heaviest influence's hemisphere, as DQS
// does, and normalized); the translation is where LBS takes the vertex's center p*:
//     v' = R (v - p*) + (sum_j w_j M_j) p*,    n' = R n.
// A vertex without a center has p* = v (cor_centers.hpp), which gives LBS exactly.
template <class S, class F, bool kNormals>
void centerOfRotationBlocks(const KernelArgs& a, std::size_t b0, std::size_t b1) {
    using V = typename S::V;
    const float* table = a.table;
    const std::size_t stride = static_cast<std::size_t>(a.tableStride);
    for (std::size_t b = b0; b < b1; ++b) {
        const std::size_t r0 = a.blockRow[b], r1 = a.blockRow[b + 1];
        const std::size_t firstVertex = b * kBlock;
        for (int s = 0; s < kBlock; s += S::W) {
            if (firstVertex + s >= a.vertexCount) break;
            V m[12], q[4], pivot[4];
            for (V& e : m) e = S::zero();
            for (V& e : q) e = S::zero();
            for (V& e : pivot) e = S::zero();
            for (std::size_t r = r0; r < r1; ++r) {
                const F fetch(a, S::loadi(a.joints + r * kBlock + s));
                const V w = S::load(a.weights + r * kBlock + s);
                for (int e = 0; e < 12; ++e) m[e] = S::fma(w, fetch.get(table + e * stride), m[e]);
                V d[4];
                for (int e = 0; e < 4; ++e) d[e] = fetch.get(table + (12 + e) * stride);
                V wq = w;
                if (r == r0) {
                    for (int e = 0; e < 4; ++e) pivot[e] = d[e];
                } else {
                    const V dot = S::fma(d[0], pivot[0], S::fma(d[1], pivot[1], S::fma(d[2], pivot[2], S::mul(d[3], pivot[3]))));
                    wq = S::flipSignWhereNegative(w, dot);
                }
                for (int e = 0; e < 4; ++e) q[e] = S::fma(wq, d[e], q[e]);
            }
            const V inv = S::invSqrtOrZero(S::fma(q[0], q[0], S::fma(q[1], q[1], S::fma(q[2], q[2], S::mul(q[3], q[3])))));
            const V rw = S::mul(q[0], inv), rx = S::mul(q[1], inv), ry = S::mul(q[2], inv), rz = S::mul(q[3], inv);
            const V two = S::set1(2.0f);
            // v' = v + 2 r x (r x v + rw v), as in DQS.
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
            const float* c = a.centers + b * 3 * kBlock + s;
            const V cx = S::load(c), cy = S::load(c + kBlock), cz = S::load(c + 2 * kBlock);
            V px, py, pz;
            rotate(S::sub(S::load(p), cx), S::sub(S::load(p + kBlock), cy), S::sub(S::load(p + 2 * kBlock), cz), px, py, pz);
            // + LBS(p*)
            px = S::add(px, S::fma(m[0], cx, S::fma(m[3], cy, S::fma(m[6], cz, m[9]))));
            py = S::add(py, S::fma(m[1], cx, S::fma(m[4], cy, S::fma(m[7], cz, m[10]))));
            pz = S::add(pz, S::fma(m[2], cx, S::fma(m[5], cy, S::fma(m[8], cz, m[11]))));
            const std::size_t left = a.vertexCount - (firstVertex + s);
            const int n = left < static_cast<std::size_t>(S::W) ? static_cast<int>(left) : S::W;
            S::store3(a.outPositions + (firstVertex + s) * 3, n, px, py, pz);
            if constexpr (kNormals) {
                const float* nq = a.bindNormals + b * 3 * kBlock + s;
                V nx, ny, nz;
                rotate(S::load(nq), S::load(nq + kBlock), S::load(nq + 2 * kBlock), nx, ny, nz);
                S::store3(a.outNormals + (firstVertex + s) * 3, n, nx, ny, nz);
            }
        }
    }
}

}  // namespace
