// The CoR skinning kernel, written once over a SIMD lane set S like the kernels in
// kernel_body.inl (whose header comment says what S and the fetch policy F provide; CoR
// also uses S::twiceReciprocalOrZero(x) = x > 0 ? 2/x : 0).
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
//
// Where the block has a palette (packed_skin.hpp), it blends one broadcast matrix and
// quaternion per palette joint, as LBS does, and takes each lane's hemisphere sign from
// the table's hemisphere rows (kernel_args.hpp): one fetch, by the lane's heaviest joint,
// instead of fetching 16 entries per lane and influence row and a 4-term dot.
template <class S, class F, bool kNormals>
void centerOfRotationBlocks(const KernelArgs& a, std::size_t b0, std::size_t b1) {
    using V = typename S::V;
    const float* table = a.table;
    const std::size_t stride = static_cast<std::size_t>(a.tableStride);
    const float* hemisphere = table + static_cast<std::size_t>(marionette::skinning_detail::kCorRows) * stride;
    for (std::size_t b = b0; b < b1; ++b) {
        const std::size_t r0 = a.blockRow[b], r1 = a.blockRow[b + 1];
        const std::size_t p0 = a.paletteRow ? a.paletteRow[b] : 0, p1 = a.paletteRow ? a.paletteRow[b + 1] : 0;
        const std::size_t firstVertex = b * kBlock;
        for (int s = 0; s < kBlock; s += S::W) {
            if (firstVertex + s >= a.vertexCount) break;
            V m[12], q[4];
            for (V& e : m) e = S::zero();
            for (V& e : q) e = S::zero();
            if (p0 != p1) {
                // Row r0 holds each lane's heaviest joint: the hemisphere's pivot.
                const F pivot(a, S::loadi(a.joints + r0 * kBlock + s));
                for (std::size_t p = p0; p < p1; ++p) {
                    const V w = S::load(a.paletteWeights + p * kBlock + s);
                    const float* col = table + a.paletteJoints[p];
                    for (int e = 0; e < 12; ++e) m[e] = S::fma(w, S::set1(col[e * stride]), m[e]);
                    const V wq = S::flipSignWhereNegative(w, pivot.get(hemisphere + a.paletteJoints[p] * stride));
                    for (int e = 0; e < 4; ++e) q[e] = S::fma(wq, S::set1(col[(12 + e) * stride]), q[e]);
                }
            } else {
                V pivot[4];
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
            }
            // The blended quaternion's rotation as a 3x3, normalization folded in
            // (k = 2 / |q|^2, one division and no square root): 30 operations once, then 9
            // FMAs per vector, where a quaternion rotation costs 18 per vector.
            const V k = S::twiceReciprocalOrZero(S::fma(q[0], q[0], S::fma(q[1], q[1], S::fma(q[2], q[2], S::mul(q[3], q[3])))));
            const V kx = S::mul(k, q[1]), ky = S::mul(k, q[2]), kz = S::mul(k, q[3]);
            const V xx = S::mul(q[1], kx), yy = S::mul(q[2], ky), zz = S::mul(q[3], kz);
            const V xy = S::mul(q[1], ky), xz = S::mul(q[1], kz), yz = S::mul(q[2], kz);
            const V wx = S::mul(q[0], kx), wy = S::mul(q[0], ky), wz = S::mul(q[0], kz);
            const V one = S::set1(1.0f);
            const V r00 = S::sub(one, S::add(yy, zz)), r01 = S::sub(xy, wz), r02 = S::add(xz, wy);
            const V r10 = S::add(xy, wz), r11 = S::sub(one, S::add(xx, zz)), r12 = S::sub(yz, wx);
            const V r20 = S::sub(xz, wy), r21 = S::add(yz, wx), r22 = S::sub(one, S::add(xx, yy));
            const float* p = a.bindPositions + b * 3 * kBlock + s;
            const float* c = a.centers + b * 3 * kBlock + s;
            const V cx = S::load(c), cy = S::load(c + kBlock), cz = S::load(c + 2 * kBlock);
            const V dx = S::sub(S::load(p), cx), dy = S::sub(S::load(p + kBlock), cy), dz = S::sub(S::load(p + 2 * kBlock), cz);
            // LBS(p*), then + R (v - p*).
            const V tx = S::fma(m[0], cx, S::fma(m[3], cy, S::fma(m[6], cz, m[9])));
            const V ty = S::fma(m[1], cx, S::fma(m[4], cy, S::fma(m[7], cz, m[10])));
            const V tz = S::fma(m[2], cx, S::fma(m[5], cy, S::fma(m[8], cz, m[11])));
            const V px = S::fma(r00, dx, S::fma(r01, dy, S::fma(r02, dz, tx)));
            const V py = S::fma(r10, dx, S::fma(r11, dy, S::fma(r12, dz, ty)));
            const V pz = S::fma(r20, dx, S::fma(r21, dy, S::fma(r22, dz, tz)));
            const std::size_t left = a.vertexCount - (firstVertex + s);
            const int n = left < static_cast<std::size_t>(S::W) ? static_cast<int>(left) : S::W;
            storeSlots<S>(a, a.outPositions, firstVertex + s, n, px, py, pz);
            if constexpr (kNormals) {
                const float* nq = a.bindNormals + b * 3 * kBlock + s;
                const V nx = S::load(nq), ny = S::load(nq + kBlock), nz = S::load(nq + 2 * kBlock);
                storeSlots<S>(a, a.outNormals, firstVertex + s, n, S::fma(r00, nx, S::fma(r01, ny, S::mul(r02, nz))),
                          S::fma(r10, nx, S::fma(r11, ny, S::mul(r12, nz))),
                          S::fma(r20, nx, S::fma(r21, ny, S::mul(r22, nz))));
            }
        }
    }
}

}  // namespace
