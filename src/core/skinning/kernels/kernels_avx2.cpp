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
// Up to kMaxChunks * 8 joints: one permute per 8 joints (the permute reads only the
// index's low 3 bits), each lane keeping its own chunk's value. Cheaper than a gather on
// CPUs where a gather costs 20 cycles or more (AMD Zen measured here).
constexpr int kMaxChunks = 4;
struct PermuteChunks {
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
struct Gather {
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
