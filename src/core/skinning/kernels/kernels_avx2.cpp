// The skinning kernels for AVX2 + FMA (8 lanes, two steps a block). Compiled with
// -mavx2 -mfma; called only when the CPU has both (fast_skinning.cpp picks the kernel at run time).
#include <immintrin.h>

#include "core/skinning/kernels/kernel_body.inl"
#include "core/skinning/kernels/cor_kernel_body.inl"

namespace {

struct Avx2 {
    static constexpr int W = 8;
    using V = __m256;
    using I = __m256i;
    static V load(const float* p) { return _mm256_loadu_ps(p); }
    static void store(float* p, V v) { _mm256_storeu_ps(p, v); }
    static I loadi(const std::int32_t* p) { return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)); }
    static V set1(float x) { return _mm256_set1_ps(x); }
    static V zero() { return _mm256_setzero_ps(); }
    static V add(V a, V b) { return _mm256_add_ps(a, b); }
    static V sub(V a, V b) { return _mm256_sub_ps(a, b); }
    static V mul(V a, V b) { return _mm256_mul_ps(a, b); }
    static V fma(V a, V b, V c) { return _mm256_fmadd_ps(a, b, c); }
    static V flipSignWhereNegative(V w, V d) {
        return _mm256_xor_ps(w, _mm256_and_ps(d, _mm256_set1_ps(-0.0f)));
    }
    static V invSqrtOrZero(V x) {
        const V positive = _mm256_cmp_ps(x, _mm256_setzero_ps(), _CMP_GT_OQ);
        return _mm256_and_ps(positive, _mm256_div_ps(_mm256_set1_ps(1.0f), _mm256_sqrt_ps(x)));
    }
    // CoR only (cor_kernel_body.inl).
    static V fms(V a, V b, V c) { return _mm256_fmsub_ps(a, b, c); }
    static V fnma(V a, V b, V c) { return _mm256_fnmadd_ps(a, b, c); }
    static V xorSign(V w, V s) { return _mm256_xor_ps(w, s); }
    static V twiceReciprocalOrZero(V x) {
        const V positive = _mm256_cmp_ps(x, _mm256_setzero_ps(), _CMP_GT_OQ);
        return _mm256_and_ps(positive, _mm256_div_ps(_mm256_set1_ps(2.0f), x));
    }
    static void store3(float* out, int n, V x, V y, V z) {
        alignas(32) float lanes[3][8];
        _mm256_store_ps(lanes[0], x);
        _mm256_store_ps(lanes[1], y);
        _mm256_store_ps(lanes[2], z);
        for (int i = 0; i < n; ++i)
            for (int c = 0; c < 3; ++c) out[3 * i + c] = lanes[c][i];
    }
};

// Up to 8 joints: each element row is one register, indexed by a permute.
struct Permute8 {
    __m256i j;
    Permute8(const KernelArgs&, __m256i idx) : j(idx) {}
    __m256 get(const float* row) const { return _mm256_permutevar8x32_ps(_mm256_loadu_ps(row), j); }
};
// LBS past 8 joints reads a block's rows as whole matrices (kernel_args.hpp) rather than
// through its fetch policy, 8 lanes a step, in two passes: elements 0..7 of each lane's joint
// line as one 256-bit load, then elements 8..11 as one 128-bit load (the 8 + 8 accumulators
// of one pass would take all 16 registers). Measured on the AMD Zen of docs/performance.md
// (loaded, alternating runs): 1.3 to 3x faster than the chunked permutes' rows at 12 and 18
// joints, 5x faster than the gathers at 200.
struct WholeMatrixRows {
    static constexpr bool kBlendsWholeMatrices = true;

    static void blendWholeMatrices(const KernelArgs& a, std::size_t r0, std::size_t r1, int s, __m256* m) {
        __m256 lo[8];
        for (__m256& v : lo) v = _mm256_setzero_ps();
        for (std::size_t r = r0; r < r1; ++r)
            for (int l = 0; l < 8; ++l)
                lo[l] = _mm256_fmadd_ps(_mm256_set1_ps(a.weights[r * kBlock + s + l]), _mm256_load_ps(line(a, r, s + l)), lo[l]);
        __m128 hi[8];
        for (__m128& v : hi) v = _mm_setzero_ps();
        for (std::size_t r = r0; r < r1; ++r)
            for (int l = 0; l < 8; ++l)
                hi[l] = _mm_fmadd_ps(_mm_set1_ps(a.weights[r * kBlock + s + l]), _mm_load_ps(line(a, r, s + l) + 8), hi[l]);
        // Elements 0..7: the 8x8 transpose (pairs of lanes by float, then by pairs, then halves).
        __m256 t[8], u[8];
        for (int i = 0; i < 8; i += 2) {
            t[i] = _mm256_unpacklo_ps(lo[i], lo[i + 1]);
            t[i + 1] = _mm256_unpackhi_ps(lo[i], lo[i + 1]);
        }
        for (int k = 0; k < 8; k += 4) {
            u[k] = _mm256_shuffle_ps(t[k], t[k + 2], 0x44);
            u[k + 1] = _mm256_shuffle_ps(t[k], t[k + 2], 0xEE);
            u[k + 2] = _mm256_shuffle_ps(t[k + 1], t[k + 3], 0x44);
            u[k + 3] = _mm256_shuffle_ps(t[k + 1], t[k + 3], 0xEE);
        }
        for (int c = 0; c < 4; ++c) {
            m[c] = _mm256_permute2f128_ps(u[c], u[4 + c], 0x20);
            m[4 + c] = _mm256_permute2f128_ps(u[c], u[4 + c], 0x31);
        }
        // Elements 8..11: lanes l and l + 4 side by side, then a 4x4 transpose per half.
        __m256 h[4];
        for (int l = 0; l < 4; ++l) h[l] = _mm256_set_m128(hi[l + 4], hi[l]);
        const __m256 v0 = _mm256_unpacklo_ps(h[0], h[1]), v1 = _mm256_unpackhi_ps(h[0], h[1]);
        const __m256 v2 = _mm256_unpacklo_ps(h[2], h[3]), v3 = _mm256_unpackhi_ps(h[2], h[3]);
        m[8] = _mm256_shuffle_ps(v0, v2, 0x44);
        m[9] = _mm256_shuffle_ps(v0, v2, 0xEE);
        m[10] = _mm256_shuffle_ps(v1, v3, 0x44);
        m[11] = _mm256_shuffle_ps(v1, v3, 0xEE);
    }
    // Lane l's joint line in row r (64-byte aligned: jointMatrices).
    static const float* line(const KernelArgs& a, std::size_t r, int l) {
        return a.jointMatrices + 16 * static_cast<std::size_t>(a.joints[r * kBlock + l]);
    }
};

// Up to kMaxChunks * 8 joints: one permute per 8 joints (the permute reads only the
// index's low 3 bits), each lane keeping its own chunk's value. Cheaper than a gather on
// CPUs where a gather costs 20 cycles or more (AMD Zen measured here).
constexpr int kMaxChunks = 4;
struct PermuteChunks : WholeMatrixRows {
    __m256i j;
    int chunks;
    __m256 inChunk[kMaxChunks];
    PermuteChunks(const KernelArgs& a, __m256i idx) : j(idx), chunks((a.jointCount + 7) / 8) {
        const __m256i chunk = _mm256_srli_epi32(idx, 3);
        for (int c = 1; c < chunks; ++c)
            inChunk[c] = _mm256_castsi256_ps(_mm256_cmpeq_epi32(chunk, _mm256_set1_epi32(c)));
    }
    __m256 get(const float* row) const {
        __m256 v = _mm256_permutevar8x32_ps(_mm256_loadu_ps(row), j);
        for (int c = 1; c < chunks; ++c)
            v = _mm256_blendv_ps(v, _mm256_permutevar8x32_ps(_mm256_loadu_ps(row + 8 * c), j), inChunk[c]);
        return v;
    }
};
// Past 32 joints: a gather per element row (LBS reads whole matrices instead).
struct Gather : WholeMatrixRows {
    __m256i j;
    Gather(const KernelArgs&, __m256i idx) : j(idx) {}
    __m256 get(const float* row) const { return _mm256_i32gather_ps(row, j, 4); }
};

}  // namespace

namespace marionette::skinning_detail {

void skinBlocksAvx2(const KernelArgs& a, std::size_t b0, std::size_t b1) {
    if (a.jointCount <= 8) skinBlocksWith<Avx2, Permute8>(a, b0, b1);
    else if (a.jointCount <= 8 * kMaxChunks) skinBlocksWith<Avx2, PermuteChunks>(a, b0, b1);
    else skinBlocksWith<Avx2, Gather>(a, b0, b1);
}

void triadAvx2(float* a, const float* b, const float* c, float s, std::size_t n) { triadWith<Avx2>(a, b, c, s, n); }

}  // namespace marionette::skinning_detail
