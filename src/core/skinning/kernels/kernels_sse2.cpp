// The skinning kernels for SSE2 (4 lanes, four steps a block): the x86-64 baseline, so
// they run on every machine this program runs on. No gather instruction: the joint
// table is read one lane at a time.
#include <emmintrin.h>

#include "core/skinning/kernels/kernel_body.inl"
#include "core/skinning/kernels/cor_kernel_body.inl"

namespace {

struct Sse2 {
    static constexpr int W = 4;
    using V = __m128;
    using I = __m128i;
    static V load(const float* p) { return _mm_loadu_ps(p); }
    static void store(float* p, V v) { _mm_storeu_ps(p, v); }
    static I loadi(const std::int32_t* p) { return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p)); }
    static V set1(float x) { return _mm_set1_ps(x); }
    static V zero() { return _mm_setzero_ps(); }
    static V add(V a, V b) { return _mm_add_ps(a, b); }
    static V sub(V a, V b) { return _mm_sub_ps(a, b); }
    static V mul(V a, V b) { return _mm_mul_ps(a, b); }
    static V fma(V a, V b, V c) { return _mm_add_ps(_mm_mul_ps(a, b), c); }
    static V flipSignWhereNegative(V w, V d) { return _mm_xor_ps(w, _mm_and_ps(d, _mm_set1_ps(-0.0f))); }
    static V invSqrtOrZero(V x) {
        const V positive = _mm_cmpgt_ps(x, _mm_setzero_ps());
        return _mm_and_ps(positive, _mm_div_ps(_mm_set1_ps(1.0f), _mm_sqrt_ps(x)));
    }
    // CoR only (cor_kernel_body.inl).
    static V fms(V a, V b, V c) { return _mm_sub_ps(_mm_mul_ps(a, b), c); }
    static V fnma(V a, V b, V c) { return _mm_sub_ps(c, _mm_mul_ps(a, b)); }
    static V xorSign(V w, V s) { return _mm_xor_ps(w, s); }
    static V twiceReciprocalOrZero(V x) {
        const V positive = _mm_cmpgt_ps(x, _mm_setzero_ps());
        return _mm_and_ps(positive, _mm_div_ps(_mm_set1_ps(2.0f), x));
    }
    static void store3(float* out, int n, V x, V y, V z) {
        alignas(16) float lanes[3][4];
        _mm_store_ps(lanes[0], x);
        _mm_store_ps(lanes[1], y);
        _mm_store_ps(lanes[2], z);
        for (int i = 0; i < n; ++i)
            for (int c = 0; c < 3; ++c) out[3 * i + c] = lanes[c][i];
    }
};

struct LaneByLane {
    alignas(16) std::int32_t idx[4];
    LaneByLane(const KernelArgs&, __m128i j) { _mm_store_si128(reinterpret_cast<__m128i*>(idx), j); }
    __m128 get(const float* row) const { return _mm_setr_ps(row[idx[0]], row[idx[1]], row[idx[2]], row[idx[3]]); }
};

}  // namespace

namespace marionette::skinning_detail {

void skinBlocksSse2(const KernelArgs& a, std::size_t b0, std::size_t b1) { skinBlocksWith<Sse2, LaneByLane>(a, b0, b1); }

void triadSse2(float* a, const float* b, const float* c, float s, std::size_t n) { triadWith<Sse2>(a, b, c, s, n); }

}  // namespace marionette::skinning_detail
