// The skinning kernels for AVX-512 (16 lanes, one block per step). Compiled with
// -mavx512f; called only when the CPU has it (fast_skinning.cpp picks the kernel at run time).
#include <immintrin.h>

#include <cstdint>

#include "core/skinning/kernels/kernel_body.inl"
#include "core/skinning/kernels/cor_kernel_body.inl"

namespace {

struct Avx512 {
    static constexpr int W = 16;
    using V = __m512;
    using I = __m512i;
    static V load(const float* p) { return _mm512_loadu_ps(p); }
    static void store(float* p, V v) { _mm512_storeu_ps(p, v); }
    static I loadi(const std::int32_t* p) { return _mm512_loadu_si512(p); }
    static V set1(float x) { return _mm512_set1_ps(x); }
    static V zero() { return _mm512_setzero_ps(); }
    static V add(V a, V b) { return _mm512_add_ps(a, b); }
    static V sub(V a, V b) { return _mm512_sub_ps(a, b); }
    static V mul(V a, V b) { return _mm512_mul_ps(a, b); }
    static V fma(V a, V b, V c) { return _mm512_fmadd_ps(a, b, c); }
    static V flipSignWhereNegative(V w, V d) {
        const I sign = _mm512_and_si512(_mm512_castps_si512(d), _mm512_set1_epi32(INT32_MIN));
        return _mm512_castsi512_ps(_mm512_xor_si512(_mm512_castps_si512(w), sign));
    }
    static V invSqrtOrZero(V x) {
        const __mmask16 positive = _mm512_cmp_ps_mask(x, _mm512_setzero_ps(), _CMP_GT_OQ);
        return _mm512_maskz_div_ps(positive, _mm512_set1_ps(1.0f), _mm512_sqrt_ps(x));
    }
    // CoR only (cor_kernel_body.inl).
    static V fms(V a, V b, V c) { return _mm512_fmsub_ps(a, b, c); }
    static V fnma(V a, V b, V c) { return _mm512_fnmadd_ps(a, b, c); }
    static V xorSign(V w, V s) { return _mm512_castsi512_ps(_mm512_xor_si512(_mm512_castps_si512(w), _mm512_castps_si512(s))); }
    static V twiceReciprocalOrZero(V x) {
        const __mmask16 positive = _mm512_cmp_ps_mask(x, _mm512_setzero_ps(), _CMP_GT_OQ);
        return _mm512_maskz_div_ps(positive, _mm512_set1_ps(2.0f), x);
    }
    // Interleaves 16 lanes of x, y, z into 48 floats with two permutes per register:
    // x and y lanes first, then z lanes over them.
    static void store3(float* out, int n, V x, V y, V z) {
        alignas(64) static const std::int32_t xy[3][16] = {
            {0, 16, 0, 1, 17, 0, 2, 18, 0, 3, 19, 0, 4, 20, 0, 5},
            {21, 0, 6, 22, 0, 7, 23, 0, 8, 24, 0, 9, 25, 0, 10, 26},
            {0, 11, 27, 0, 12, 28, 0, 13, 29, 0, 14, 30, 0, 15, 31, 0}};
        alignas(64) static const std::int32_t zi[3][16] = {
            {0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3, 4, 4, 4, 5},
            {5, 5, 6, 6, 6, 7, 7, 7, 8, 8, 8, 9, 9, 9, 10, 10},
            {10, 11, 11, 11, 12, 12, 12, 13, 13, 13, 14, 14, 14, 15, 15, 15}};
        static const __mmask16 zLanes[3] = {0x4924, 0x2492, 0x9249};
        const int floats = 3 * n;
        for (int q = 0; q < 3; ++q) {
            const V t = _mm512_permutex2var_ps(x, _mm512_load_si512(xy[q]), y);
            const V o = _mm512_mask_permutexvar_ps(t, zLanes[q], _mm512_load_si512(zi[q]), z);
            const int left = floats - 16 * q;
            if (left >= 16) {
                _mm512_storeu_ps(out + 16 * q, o);
            } else {
                if (left > 0) _mm512_mask_storeu_ps(out + 16 * q, static_cast<__mmask16>((1u << left) - 1u), o);
                return;
            }
        }
    }
    // storeSlots's scatter (kernel_body.inl): lane l's x y z go to out + 3 * vertex[l]. Two
    // rounds of unpacks leave each 128-bit quarter q of r[k] holding lane 4q + k as x y z 0;
    // each lane is then one 8-byte and one 4-byte store. (A masked 512-bit store per lane
    // measured the same, ~1 ns a vertex for positions and normals: the stores bound it;
    // vscatterdps is slow on this AMD EPYC.)
    static void scatter3(float* out, const std::int32_t* vertex, int n, V x, V y, V z) {
        const auto lo = [](V a, V b) { return _mm512_castpd_ps(_mm512_unpacklo_pd(_mm512_castps_pd(a), _mm512_castps_pd(b))); };
        const auto hi = [](V a, V b) { return _mm512_castpd_ps(_mm512_unpackhi_pd(_mm512_castps_pd(a), _mm512_castps_pd(b))); };
        const V xy0 = _mm512_unpacklo_ps(x, y), xy1 = _mm512_unpackhi_ps(x, y);
        const V z0 = _mm512_unpacklo_ps(z, _mm512_setzero_ps()), z1 = _mm512_unpackhi_ps(z, _mm512_setzero_ps());
        const V r[4] = {lo(xy0, z0), hi(xy0, z0), lo(xy1, z1), hi(xy1, z1)};
        __m128 lane[16];
        for (int k = 0; k < 4; ++k) {
            lane[k] = _mm512_castps512_ps128(r[k]);
            lane[4 + k] = _mm512_extractf32x4_ps(r[k], 1);
            lane[8 + k] = _mm512_extractf32x4_ps(r[k], 2);
            lane[12 + k] = _mm512_extractf32x4_ps(r[k], 3);
        }
#pragma GCC unroll 16
        for (int l = 0; l < 16; ++l) {
            if (l >= n) return;
            const __m128 q = lane[l];
            float* to = out + 3 * static_cast<std::size_t>(vertex[l]);
            _mm_storel_pi(reinterpret_cast<__m64*>(to), q);
            _mm_store_ss(to + 2, _mm_movehl_ps(q, q));
        }
    }
};

// Up to 16 joints: each element row is one register, indexed by a permute.
struct Permute16 {
    __m512i j;
    Permute16(const KernelArgs&, __m512i idx) : j(idx) {}
    __m512 get(const float* row) const { return _mm512_permutexvar_ps(j, _mm512_loadu_ps(row)); }
};
// Up to 32 joints: a two-register permute.
struct Permute32 {
    __m512i j;
    Permute32(const KernelArgs&, __m512i idx) : j(idx) {}
    __m512 get(const float* row) const {
        return _mm512_permutex2var_ps(_mm512_loadu_ps(row), j, _mm512_loadu_ps(row + 16));
    }
};
// LBS past 32 joints reads a block's rows as whole matrices (kernel_args.hpp) rather than
// through its fetch policy: the policies for more joints derive from this.
struct WholeMatrixRows {
    static constexpr bool kBlendsWholeMatrices = true;

    // m[e] = lane l's sum over the block's rows of weight * M_joint[e]: per lane and row one
    // index load, one 64-byte matrix load and one FMA with the broadcast weight, whatever the
    // skeleton's size; then the 16 lanes' matrices are transposed into the 12 element rows.
    static void blendWholeMatrices(const KernelArgs& a, std::size_t r0, std::size_t r1, int /*s: 0, one step a block*/, __m512* m) {
        __m512 acc[16];
        for (__m512& v : acc) v = _mm512_setzero_ps();
        for (std::size_t r = r0; r < r1; ++r) {
            const std::int32_t* joint = a.joints + r * kBlock;
            const float* weight = a.weights + r * kBlock;
            for (int l = 0; l < 16; ++l)
                acc[l] = _mm512_fmadd_ps(_mm512_set1_ps(weight[l]),
                                         _mm512_load_ps(a.jointMatrices + 16 * static_cast<std::size_t>(joint[l])), acc[l]);
        }
        transposeToElements(acc, m);
    }

    // The 16x16 transpose, stopped at the 12 rows LBS needs: acc[l] holds lane l's elements
    // 0..15, m[e] gets element e of every lane. Pairs of lanes interleave by float, then by
    // pairs of floats, leaving in each register four lanes' elements {c, 4+c, 8+c, 12+c}, one
    // per 128-bit quarter; two rounds of quarter shuffles then gather each element's quarters.
    static void transposeToElements(const __m512* acc, __m512* m) {
        __m512 t[16], u[16];
        for (int i = 0; i < 16; i += 2) {
            t[i] = _mm512_unpacklo_ps(acc[i], acc[i + 1]);
            t[i + 1] = _mm512_unpackhi_ps(acc[i], acc[i + 1]);
        }
        const auto lo = [](__m512 x, __m512 y) { return _mm512_castpd_ps(_mm512_unpacklo_pd(_mm512_castps_pd(x), _mm512_castps_pd(y))); };
        const auto hi = [](__m512 x, __m512 y) { return _mm512_castpd_ps(_mm512_unpackhi_pd(_mm512_castps_pd(x), _mm512_castps_pd(y))); };
        for (int k = 0; k < 16; k += 4) {
            u[k] = lo(t[k], t[k + 2]);
            u[k + 1] = hi(t[k], t[k + 2]);
            u[k + 2] = lo(t[k + 1], t[k + 3]);
            u[k + 3] = hi(t[k + 1], t[k + 3]);
        }
        for (int c = 0; c < 4; ++c) {
            const __m512 v0 = _mm512_shuffle_f32x4(u[c], u[4 + c], 0x44), v1 = _mm512_shuffle_f32x4(u[c], u[4 + c], 0xEE);
            const __m512 v2 = _mm512_shuffle_f32x4(u[8 + c], u[12 + c], 0x44), v3 = _mm512_shuffle_f32x4(u[8 + c], u[12 + c], 0xEE);
            m[c] = _mm512_shuffle_f32x4(v0, v2, 0x88);
            m[4 + c] = _mm512_shuffle_f32x4(v0, v2, 0xDD);
            m[8 + c] = _mm512_shuffle_f32x4(v1, v3, 0x88);
        }
    }
};

// Up to kMaxChunks * 32 joints: one two-register permute per 32 joints (the permute reads
// only the index's low 5 bits), each lane keeping its own chunk's value. A handful of
// permutes is much cheaper than a gather, which takes ~25 cycles here.
constexpr int kMaxChunks = 4;  // measured: at 7 chunks this is no faster than the gather
struct PermuteChunks : WholeMatrixRows {
    __m512i j;
    int chunks;
    __mmask16 inChunk[kMaxChunks];
    PermuteChunks(const KernelArgs& a, __m512i idx) : j(idx), chunks((a.jointCount + 31) / 32) {
        const __m512i chunk = _mm512_srli_epi32(idx, 5);
        for (int c = 1; c < chunks; ++c) inChunk[c] = _mm512_cmpeq_epi32_mask(chunk, _mm512_set1_epi32(c));
    }
    __m512 get(const float* row) const {
        __m512 v = _mm512_permutex2var_ps(_mm512_loadu_ps(row), j, _mm512_loadu_ps(row + 16));
        for (int c = 1; c < chunks; ++c)
            v = _mm512_mask_mov_ps(v, inChunk[c],
                                   _mm512_permutex2var_ps(_mm512_loadu_ps(row + 32 * c), j, _mm512_loadu_ps(row + 32 * c + 16)));
        return v;
    }
};
// Past 128 joints: a gather per element row (about 25 cycles each here); LBS reads a
// block's rows as whole matrices instead (WholeMatrixRows).
struct Gather : WholeMatrixRows {
    __m512i j;
    Gather(const KernelArgs&, __m512i idx) : j(idx) {}
    __m512 get(const float* row) const { return _mm512_i32gather_ps(j, row, 4); }
};

}  // namespace

namespace marionette::skinning_detail {

void skinBlocksAvx512(const KernelArgs& a, std::size_t b0, std::size_t b1) {
    if (a.jointCount <= 16) skinBlocksWith<Avx512, Permute16>(a, b0, b1);
    else if (a.jointCount <= 32) skinBlocksWith<Avx512, Permute32>(a, b0, b1);
    else if (a.jointCount <= 32 * kMaxChunks) skinBlocksWith<Avx512, PermuteChunks>(a, b0, b1);
    else skinBlocksWith<Avx512, Gather>(a, b0, b1);
}

void triadAvx512(float* a, const float* b, const float* c, float s, std::size_t n) { triadWith<Avx512>(a, b, c, s, n); }

}  // namespace marionette::skinning_detail
