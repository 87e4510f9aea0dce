// The CoR skinning kernel, written once over a SIMD lane set S like the kernels in
// kernel_body.inl (whose header comment says what S and the fetch policy F provide; CoR
// also uses S::twiceReciprocalOrZero(x) = x > 0 ? 2/x : 0, S::fms(a, b, c) = a*b - c,
// S::fnma(a, b, c) = c - a*b and S::xorSign(w, s), w with its sign bit flipped where s's
// is set).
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
// quaternion per palette joint, as LBS does, read from the joint's 64-byte line of
// jointMatrices (12 matrix elements, then the quaternion: 16 constant offsets, where the
// table's rows cost an address computation each), and takes each lane's hemisphere sign
// from the table's hemisphere rows (kernel_args.hpp): one fetch by the lane's heaviest
// joint and one xor, instead of fetching 16 entries per lane and influence row and a
// 4-term dot. Where no pair of joints that share a vertex has a negative quaternion dot
// (the table's signs chosen for it, kernel_args.hpp), no weight flips and kFlips = false
// skips the signs altogether: the per-lane signs cost about 15% of CoR's time on the 1M
// tube (a permute and an xor per palette joint, and the joints row r0, read only for them).
template <class S, class F, bool kNormals, bool kFlips>
void corBlocks(const KernelArgs& a, std::size_t b0, std::size_t b1) {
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
                // signed(w, joint): the weight with the sign the joint takes in each lane.
                const auto blendPalette = [&](auto signedWeight) {
                    for (std::size_t p = p0; p < p1; ++p) {
                        const V w = S::load(a.paletteWeights + p * kBlock + s);
                        const float* line = a.jointMatrices + 16 * static_cast<std::size_t>(a.paletteJoints[p]);
                        for (int e = 0; e < 12; ++e) m[e] = S::fma(w, S::set1(line[e]), m[e]);
                        const V wq = signedWeight(w, a.paletteJoints[p]);
                        for (int e = 0; e < 4; ++e) q[e] = S::fma(wq, S::set1(line[12 + e]), q[e]);
                    }
                };
                if constexpr (kFlips) {
                    // Row r0 holds each lane's heaviest joint: the hemisphere's pivot.
                    const F pivot(a, S::loadi(a.joints + r0 * kBlock + s));
                    blendPalette([&](V w, std::int32_t j) { return S::xorSign(w, pivot.get(hemisphere + j * stride)); });
                } else {
                    blendPalette([](V w, std::int32_t) { return w; });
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
                    if constexpr (kFlips) {
                        if (r == r0) {
                            for (int e = 0; e < 4; ++e) pivot[e] = d[e];
                        } else {
                            const V dot = S::fma(d[0], pivot[0], S::fma(d[1], pivot[1], S::fma(d[2], pivot[2], S::mul(d[3], pivot[3]))));
                            wq = S::flipSignWhereNegative(w, dot);
                        }
                    }
                    for (int e = 0; e < 4; ++e) q[e] = S::fma(wq, d[e], q[e]);
                }
            }
            // The blended quaternion's rotation as a 3x3, normalization folded in
            // (k = 2 / |q|^2, one division and no square root), with the products summed
            // into FMAs: 4 + 2 for k, 6 scaled components, 6 off-diagonal and 5 diagonal
            // FMAs, 23 operations once, then 9 FMAs per vector, where a quaternion rotation
            // costs 18 per vector.
            const V k = S::twiceReciprocalOrZero(S::fma(q[0], q[0], S::fma(q[1], q[1], S::fma(q[2], q[2], S::mul(q[3], q[3])))));
            const V kx = S::mul(k, q[1]), ky = S::mul(k, q[2]), kz = S::mul(k, q[3]);
            const V wx = S::mul(q[0], kx), wy = S::mul(q[0], ky), wz = S::mul(q[0], kz);
            const V one = S::set1(1.0f);
            const V oneMinusXx = S::fnma(q[1], kx, one), oneMinusYy = S::fnma(q[2], ky, one);
            const V r00 = S::fnma(q[3], kz, oneMinusYy), r01 = S::fms(q[1], ky, wz), r02 = S::fma(q[1], kz, wy);
            const V r10 = S::fma(q[1], ky, wz), r11 = S::fnma(q[3], kz, oneMinusXx), r12 = S::fms(q[2], kz, wx);
            const V r20 = S::fms(q[1], kz, wy), r21 = S::fma(q[2], kz, wx), r22 = S::fnma(q[2], ky, oneMinusXx);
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

template <class S, class F, bool kNormals>
void centerOfRotationBlocks(const KernelArgs& a, std::size_t b0, std::size_t b1) {
    if (a.corOneHemisphere) corBlocks<S, F, kNormals, false>(a, b0, b1);
    else corBlocks<S, F, kNormals, true>(a, b0, b1);
}

}  // namespace
