#include "core/psd/pose_space_deformer.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <immintrin.h>

#include "core/error.hpp"
#include "core/io/obj/obj_reader.hpp"
#include "core/io/pose_file.hpp"
#include "core/pose/forward_kinematics.hpp"
#include "core/psd/psd_file.hpp"
#include "core/skinning/packed_skin.hpp"

namespace marionette {

namespace {

// Two centers closer than this (radians, over all pose-space joints) are the same pose.
constexpr double kSamePose = 1e-4;

// A joint's rotation relative to its rest as a rotation vector (axis times angle, the
// angle in [0, pi]).
Eigen::Vector3d rotationVector(const Quat& rest, const Quat& posed) {
    Eigen::Quaterniond q = (rest.cast<double>().conjugate() * posed.cast<double>()).normalized();
    if (q.w() < 0) q.coeffs() = -q.coeffs();
    const double s = q.vec().norm();
    if (s < 1e-12) return 2.0 * q.vec();  // small angles: 2 sin(a/2) axis ~ a axis
    return (2.0 * std::atan2(s, q.w()) / s) * q.vec();
}

double gaussian(double distance, double width) { return std::exp(-(distance * distance) / (width * width)); }

[[noreturn]] void failAt(const PsdExample& e, const std::string& what) { throw InputError(e.source, e.line, what); }

std::string where(const PsdExample& e) { return e.line > 0 ? "line " + std::to_string(e.line) : e.source; }

// PackedSkin's layout: blocks of 16 vertices, a row of x's, one of y's, one of z's.
constexpr std::size_t kPackedLanes = PackedSkin::kBlockVertices;
constexpr std::size_t kPackedBlockFloats = 3 * kPackedLanes;
constexpr float kQuantizedMax = 32767;  // 16-bit entries
constexpr float kByteMax = 127;          // 8-bit entries
// Corrected rest meshes this big (~350,000 vertices) are written with streaming stores.
constexpr std::size_t kStreamingBytes = std::size_t{4} << 20;

// The mesh vertex in lane `lane` of packed block `block`: the one place that knows how the
// packed layout orders vertices (its slots, which may not be mesh order: PackedSkin groups
// vertices by joint set where that pays). A padding lane past the last vertex gives
// `packed.vertexCount()`, which callers skip.
std::size_t vertexOfLane(const PackedSkin& packed, std::size_t block, std::size_t lane) {
    const std::size_t slot = block * kPackedLanes + lane;
    const auto n = static_cast<std::size_t>(packed.vertexCount());
    return slot < n ? static_cast<std::size_t>(packed.vertexOfSlot(slot)) : n;
}

// The corrections' arrays as plain pointers, for the kernels below.
struct BlockEntries {
    const std::uint32_t *uniformBegin, *byteBegin, *quantizedBegin, *floatBegin;
    const std::uint32_t* uniformExample;
    const float* uniformDeltas;
    const std::uint32_t* byteExample;
    const float *byteOffsets, *byteScale;
    const std::int8_t* byteDeltas;
    const std::uint32_t* quantizedExample;
    const float* quantizedScale;
    const std::int16_t* quantizedDeltas;
    const std::uint32_t* floatExample;
    const float* floatDeltas;
    explicit BlockEntries(const PoseSpaceDeformer::Corrections& c)
        : uniformBegin(c.uniformBegin.data()), byteBegin(c.byteBegin.data()), quantizedBegin(c.quantizedBegin.data()),
          floatBegin(c.floatBegin.data()), uniformExample(c.uniformExample.data()), uniformDeltas(c.uniformDeltas.data()),
          byteExample(c.byteExample.data()), byteOffsets(c.byteOffsets.data()), byteScale(c.byteScale.data()),
          byteDeltas(c.byteDeltas.data()), quantizedExample(c.quantizedExample.data()),
          quantizedScale(c.quantizedScale.data()), quantizedDeltas(c.quantizedDeltas.data()),
          floatExample(c.floatExample.data()), floatDeltas(c.floatDeltas.data()) {}
};

// What block i's uniform entries and its 8-bit entries' midpoints add to each of its rows
// (x, y, z): one number a row, added to the 16 lanes once, after the per-lane entries.
inline void addRowShifts(const BlockEntries& e, std::size_t i, const float* weights, float shift[3]) {
    for (std::uint32_t r = e.uniformBegin[i]; r < e.uniformBegin[i + 1]; ++r) {
        const float w = weights[e.uniformExample[r]];
        for (int row = 0; row < 3; ++row) shift[row] += w * e.uniformDeltas[3 * std::size_t(r) + row];
    }
    for (std::uint32_t r = e.byteBegin[i]; r < e.byteBegin[i + 1]; ++r) {
        const float w = weights[e.byteExample[r]];
        for (int row = 0; row < 3; ++row) shift[row] += w * e.byteOffsets[3 * std::size_t(r) + row];
    }
}

// sum (a block's 48 floats) += each of block i's entries times its example's weight. An
// example whose weight is exactly zero adds exactly nothing, so its per-lane entries are
// skipped. 48 contiguous values and one broadcast factor per entry: the compiler
// vectorizes each into loads, (for integers) a widening conversion, and FMAs.
inline void addBlockEntries(const BlockEntries& e, std::size_t i, const float* weights, float* __restrict sum) {
    for (std::uint32_t r = e.byteBegin[i]; r < e.byteBegin[i + 1]; ++r) {
        const float w = weights[e.byteExample[r]];
        if (w == 0.0f) continue;
        const float s = w * e.byteScale[r];
        const std::int8_t* __restrict q = e.byteDeltas + kPackedBlockFloats * std::size_t(r);
        for (std::size_t c = 0; c < kPackedBlockFloats; ++c) sum[c] += s * float(q[c]);
    }
    for (std::uint32_t r = e.quantizedBegin[i]; r < e.quantizedBegin[i + 1]; ++r) {
        const float w = weights[e.quantizedExample[r]];
        if (w == 0.0f) continue;
        const float s = w * e.quantizedScale[r];
        const std::int16_t* __restrict q = e.quantizedDeltas + kPackedBlockFloats * std::size_t(r);
        for (std::size_t c = 0; c < kPackedBlockFloats; ++c) sum[c] += s * float(q[c]);
    }
    for (std::uint32_t r = e.floatBegin[i]; r < e.floatBegin[i + 1]; ++r) {
        const float w = weights[e.floatExample[r]];
        if (w == 0.0f) continue;
        const float* __restrict d = e.floatDeltas + kPackedBlockFloats * std::size_t(r);
        for (std::size_t c = 0; c < kPackedBlockFloats; ++c) sum[c] += w * d[c];
    }
    float shift[3] = {0, 0, 0};
    addRowShifts(e, i, weights, shift);
    for (int row = 0; row < 3; ++row)
        for (std::size_t l = 0; l < kPackedLanes; ++l) sum[row * kPackedLanes + l] += shift[row];
}

// out block = rest block + its entries' weighted deltas, for each corrected block: one
// streaming pass that reads the rest and the deltas and writes each block once. Compiled
// for AVX-512, AVX2 and the baseline, picked once per call by the CPU (a block's 48 floats
// are 3 AVX-512 registers).
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default"))) void addBlockCorrections(
    std::size_t count, const std::uint32_t* blocks, const BlockEntries& entries, const float* weights, const float* rest,
    float* out) {
    for (std::size_t i = 0; i < count; ++i) {
        const std::size_t o = std::size_t(blocks[i]) * kPackedBlockFloats;
        float sum[kPackedBlockFloats];
        for (std::size_t c = 0; c < kPackedBlockFloats; ++c) sum[c] = rest[o + c];
        addBlockEntries(entries, i, weights, sum);
        for (std::size_t c = 0; c < kPackedBlockFloats; ++c) out[o + c] = sum[c];
    }
}

// The same pass in AVX-512 intrinsics, which the compiler's vectorization of
// addBlockEntries does not match (Psd8Rest on Model1, dense: 9 us against 16.5), and with
// streaming stores where kStreaming: a corrected block goes to memory without first being
// read into the cache (the read a plain store makes), a third of this pass's traffic on a
// big mesh; `out` must then be 64-byte aligned (CacheLineAllocator). The same arithmetic
// as addBlockEntries, in the same order.
// 16 8-bit or 16-bit integers as 16 floats. (GCC 12's own intrinsics seed these
// conversions with an "undefined" register, which -Wmaybe-uninitialized reports as ours:
// GCC bug 105593, fixed in GCC 13.)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
__attribute__((target("avx512f,avx512bw"))) inline __m512 widen(const std::int8_t* q) {
    return _mm512_cvtepi32_ps(_mm512_cvtepi8_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(q))));
}
__attribute__((target("avx512f,avx512bw"))) inline __m512 widen(const std::int16_t* q) {
    return _mm512_cvtepi32_ps(_mm512_cvtepi16_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(q))));
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

// x, y, z (a block's rows) += w * each row of 48 integers, for entries [begin, end).
template <class Integer>
__attribute__((target("avx512f,avx512bw"))) inline void addIntegerEntries(std::uint32_t begin, std::uint32_t end,
                                                                         const std::uint32_t* example, const float* scale,
                                                                         const Integer* deltas, const float* weights,
                                                                         __m512& x, __m512& y, __m512& z) {
    for (std::uint32_t r = begin; r < end; ++r) {
        const float w = weights[example[r]];
        if (w == 0.0f) continue;
        const __m512 s = _mm512_set1_ps(w * scale[r]);
        const Integer* q = deltas + kPackedBlockFloats * std::size_t(r);
        x = _mm512_fmadd_ps(s, widen(q), x);
        y = _mm512_fmadd_ps(s, widen(q + 16), y);
        z = _mm512_fmadd_ps(s, widen(q + 32), z);
    }
}

template <bool kStreaming>
__attribute__((target("avx512f,avx512bw"))) void addBlockCorrectionsAvx512(std::size_t count, const std::uint32_t* blocks,
                                                                          const BlockEntries& e, const float* weights,
                                                                          const float* rest, float* out) {
    for (std::size_t i = 0; i < count; ++i) {
        const std::size_t o = std::size_t(blocks[i]) * kPackedBlockFloats;
        __m512 x = _mm512_loadu_ps(rest + o), y = _mm512_loadu_ps(rest + o + 16), z = _mm512_loadu_ps(rest + o + 32);
        addIntegerEntries(e.byteBegin[i], e.byteBegin[i + 1], e.byteExample, e.byteScale, e.byteDeltas, weights, x, y, z);
        addIntegerEntries(e.quantizedBegin[i], e.quantizedBegin[i + 1], e.quantizedExample, e.quantizedScale,
                          e.quantizedDeltas, weights, x, y, z);
        for (std::uint32_t r = e.floatBegin[i]; r < e.floatBegin[i + 1]; ++r) {
            const float w = weights[e.floatExample[r]];
            if (w == 0.0f) continue;
            const __m512 s = _mm512_set1_ps(w);
            const float* d = e.floatDeltas + kPackedBlockFloats * std::size_t(r);
            x = _mm512_fmadd_ps(s, _mm512_loadu_ps(d), x);
            y = _mm512_fmadd_ps(s, _mm512_loadu_ps(d + 16), y);
            z = _mm512_fmadd_ps(s, _mm512_loadu_ps(d + 32), z);
        }
        float shift[3] = {0, 0, 0};
        addRowShifts(e, i, weights, shift);
        x = _mm512_add_ps(x, _mm512_set1_ps(shift[0]));
        y = _mm512_add_ps(y, _mm512_set1_ps(shift[1]));
        z = _mm512_add_ps(z, _mm512_set1_ps(shift[2]));
        if constexpr (kStreaming) {
            _mm512_stream_ps(out + o, x);
            _mm512_stream_ps(out + o + 16, y);
            _mm512_stream_ps(out + o + 32, z);
        } else {
            _mm512_storeu_ps(out + o, x);
            _mm512_storeu_ps(out + o + 16, y);
            _mm512_storeu_ps(out + o + 32, z);
        }
    }
    if constexpr (kStreaming) _mm_sfence();  // the streamed lines are visible before the skinning reads them
}

// The largest error of a vertex's correction (lanes `real` of a block) when `delta` is
// stored as `approx`.
float worstError(const float* delta, const float* approx, const bool* real) {
    float worst = 0;
    for (std::size_t l = 0; l < kPackedLanes; ++l) {
        if (!real[l]) continue;
        Vec3 error;
        for (int row = 0; row < 3; ++row) error[row] = delta[row * kPackedLanes + l] - approx[row * kPackedLanes + l];
        worst = std::max(worst, error.norm());
    }
    return worst;
}

// Example `example`'s 48 deltas of a block (zero in the padding lanes, those not `real`)
// as the first kind of entry (Corrections) whose every vertex is within `keep` of them,
// appended to `out`'s arrays of that kind.
void appendBlockEntry(std::uint32_t example, const float* delta, const bool* real, float keep,
                      PoseSpaceDeformer::Corrections& out) {
    float midpoint[3], approx[kPackedBlockFloats];
    for (int row = 0; row < 3; ++row) {
        float lo = INFINITY, hi = -INFINITY;
        for (std::size_t l = 0; l < kPackedLanes; ++l)
            if (real[l]) lo = std::min(lo, delta[row * kPackedLanes + l]), hi = std::max(hi, delta[row * kPackedLanes + l]);
        midpoint[row] = 0.5f * (lo + hi);
    }
    for (std::size_t j = 0; j < kPackedBlockFloats; ++j) approx[j] = midpoint[j / kPackedLanes];
    if (worstError(delta, approx, real) <= keep) {
        out.uniformExample.push_back(example);
        out.uniformDeltas.insert(out.uniformDeltas.end(), midpoint, midpoint + 3);
        return;
    }
    float largest = 0;  // of |delta - midpoint|; not zero, or the uniform entry would have done
    for (std::size_t j = 0; j < kPackedBlockFloats; ++j)
        if (real[j % kPackedLanes]) largest = std::max(largest, std::abs(delta[j] - approx[j]));
    float scale = largest / kByteMax;
    std::int8_t bytes[kPackedBlockFloats];
    for (std::size_t j = 0; j < kPackedBlockFloats; ++j) {
        const float residual = real[j % kPackedLanes] ? delta[j] - approx[j] : 0.0f;
        bytes[j] = static_cast<std::int8_t>(std::clamp(std::lround(residual / scale), -127L, 127L));
        approx[j] += scale * float(bytes[j]);
    }
    if (worstError(delta, approx, real) <= keep) {
        out.byteExample.push_back(example);
        out.byteOffsets.insert(out.byteOffsets.end(), midpoint, midpoint + 3);
        out.byteScale.push_back(scale);
        out.byteDeltas.insert(out.byteDeltas.end(), bytes, bytes + kPackedBlockFloats);
        return;
    }
    largest = 0;
    for (std::size_t j = 0; j < kPackedBlockFloats; ++j) largest = std::max(largest, std::abs(delta[j]));
    scale = largest / kQuantizedMax;
    std::int16_t quantized[kPackedBlockFloats];
    for (std::size_t j = 0; j < kPackedBlockFloats; ++j) {
        quantized[j] = static_cast<std::int16_t>(std::clamp(std::lround(delta[j] / scale), -32767L, 32767L));
        approx[j] = scale * float(quantized[j]);
    }
    if (worstError(delta, approx, real) <= keep) {
        out.quantizedExample.push_back(example);
        out.quantizedScale.push_back(scale);
        out.quantizedDeltas.insert(out.quantizedDeltas.end(), quantized, quantized + kPackedBlockFloats);
        return;
    }
    out.floatExample.push_back(example);
    out.floatDeltas.insert(out.floatDeltas.end(), delta, delta + kPackedBlockFloats);
}

std::atomic<std::uint64_t> nextSerial{1};

}  // namespace

PoseSpaceDeformer::PoseSpaceDeformer(CharacterPtr character, std::vector<PsdExample> examples, std::vector<int> joints)
    : character_(std::move(character)), examples_(std::move(examples)), joints_(std::move(joints)), serial_(nextSerial++) {
    const Character& c = *character_;
    const Skeleton& skeleton = c.skeleton;
    if (examples_.empty()) throw std::invalid_argument("pose-space deformation needs at least one example");
    for (const PsdExample& e : examples_) {
        if (e.pose.size() != skeleton.size())
            failAt(e, "the pose has " + std::to_string(e.pose.size()) + " joints, the character " +
                          std::to_string(skeleton.size()));
        if (e.target.size() != c.mesh.positions.size())
            failAt(e, "the target mesh has " + std::to_string(e.target.size()) + " vertices, the character " +
                          std::to_string(c.mesh.positions.size()));
    }
    const Pose rest = Pose::rest(skeleton);
    if (joints_.empty()) {
        // The joints whose rotation differs somewhere among the rest pose and the examples.
        for (int j = 0; j < skeleton.size(); ++j) {
            bool differs = false;
            for (const PsdExample& e : examples_)
                differs = differs || rotationVector(rest[j].rotation, e.pose[j].rotation).norm() > 1e-6;
            if (differs) joints_.push_back(j);
        }
    }
    centers_.push_back(features(rest));
    for (const PsdExample& e : examples_) centers_.push_back(features(e.pose));
    const std::size_t n = centers_.size();
    for (std::size_t a = 1; a < n; ++a) {
        if ((centers_[a] - centers_[0]).norm() < kSamePose)
            failAt(examples_[a - 1], "this example's pose is the rest pose (on the pose-space joints), which gets no correction");
        for (std::size_t b = 1; b < a; ++b)
            if ((centers_[a] - centers_[b]).norm() < kSamePose)
                failAt(examples_[a - 1], "this example has the same pose (on the pose-space joints) as the one on " +
                                             where(examples_[b - 1]));
    }
    // Width: the mean distance from each center to its nearest other.
    double sum = 0;
    for (std::size_t a = 0; a < n; ++a) {
        double nearest = INFINITY;
        for (std::size_t b = 0; b < n; ++b)
            if (a != b) nearest = std::min(nearest, (centers_[a] - centers_[b]).norm());
        sum += nearest;
    }
    width_ = sum / static_cast<double>(n);
    Eigen::MatrixXd phi(n, n);
    for (std::size_t a = 0; a < n; ++a)
        for (std::size_t b = 0; b < n; ++b) phi(a, b) = gaussian((centers_[a] - centers_[b]).norm(), width_);
    // The Gaussian kernel matrix of distinct centers is positive definite: invertible.
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(phi);
    if (!lu.isInvertible()) throw std::invalid_argument("pose-space deformation: the examples' poses are too close to tell apart");
    // The interpolant at x is sum_c lambda_c phi(|x - x_c|) with lambda solving phi * lambda
    // = values; so example k's weight at x is row k of phi^-1 applied to the kernel values.
    cardinal_ = lu.inverse().bottomRows(n - 1);
}

Eigen::VectorXd PoseSpaceDeformer::features(const Pose& pose) const {
    const Skeleton& skeleton = character_->skeleton;
    Eigen::VectorXd x(3 * joints_.size());
    for (std::size_t k = 0; k < joints_.size(); ++k)
        x.segment<3>(3 * k) = rotationVector(skeleton.joint(joints_[k]).rest.rotation, pose[joints_[k]].rotation);
    return x;
}

void PoseSpaceDeformer::exampleWeights(const Pose& pose, std::vector<double>& out) const {
    const Eigen::VectorXd x = features(pose);
    Eigen::VectorXd phi(centers_.size());
    for (std::size_t c = 0; c < centers_.size(); ++c) phi[c] = gaussian((x - centers_[c]).norm(), width_);
    const Eigen::VectorXd w = cardinal_ * phi;
    out.assign(w.data(), w.data() + w.size());
}

void PoseSpaceDeformer::correctedRest(const SkinningMethod& method, const Pose& pose, std::vector<Vec3>& out) const {
    const Corrections& corr = corrections(method);
    thread_local std::vector<double> weights;
    thread_local std::vector<float> w;
    exampleWeights(pose, weights);
    w.assign(weights.begin(), weights.end());
    out = character_->mesh.positions;
    const std::size_t n = out.size();
    const PackedSkin& packed = *packedSkin(*character_);  // the blocks are its slots
    const BlockEntries entries(corr);
    for (std::size_t i = 0; i < corr.blocks.size(); ++i) {
        float sum[kPackedBlockFloats] = {};
        addBlockEntries(entries, i, w.data(), sum);
        for (std::size_t l = 0; l < kPackedLanes; ++l) {
            const std::size_t v = vertexOfLane(packed, corr.blocks[i], l);
            if (v < n) out[v] += Vec3(sum[l], sum[kPackedLanes + l], sum[2 * kPackedLanes + l]);
        }
    }
}

void PoseSpaceDeformer::correctedRestPacked(const SkinningMethod& method, const Pose& pose, PackedCorrectedRest& out) const {
    const Corrections& corr = corrections(method);
    const std::vector<float>& rest = packedSkin(*character_)->positions();
    if (out.filledFor != serial_ || out.method != &method || out.positions.size() != rest.size()) {
        out.positions.assign(rest.begin(), rest.end());  // once: the blocks no example moves stay the rest
        out.filledFor = serial_;
        out.method = &method;
    }
    thread_local std::vector<double> weights;
    thread_local std::vector<float> w;
    exampleWeights(pose, weights);
    w.assign(weights.begin(), weights.end());
    static const bool avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw");
    float* to = out.positions.data();
    // Streaming stores leave the corrected blocks in memory, not in the caches: right for a
    // buffer too big to be there when the skinning reads it, wrong for a small one, which
    // the skinning would then read back from memory (Model1: LBS on the corrected mesh took
    // 46 us instead of 30).
    const bool big = out.positions.size() * sizeof(float) >= kStreamingBytes;
    const BlockEntries entries(corr);
    if (avx512 && big && reinterpret_cast<std::uintptr_t>(to) % 64 == 0)
        addBlockCorrectionsAvx512<true>(corr.blocks.size(), corr.blocks.data(), entries, w.data(), rest.data(), to);
    else if (avx512)
        addBlockCorrectionsAvx512<false>(corr.blocks.size(), corr.blocks.data(), entries, w.data(), rest.data(), to);
    else
        addBlockCorrections(corr.blocks.size(), corr.blocks.data(), entries, w.data(), rest.data(), to);
}

const PoseSpaceDeformer::Corrections& PoseSpaceDeformer::corrections(const SkinningMethod& method) const {
    std::lock_guard lock(mutex_);
    auto& slot = corrections_[&method];
    if (slot) return *slot;

    const Character& c = *character_;
    const std::vector<Vec3>& rest = c.mesh.positions;
    const std::size_t n = rest.size(), k = examples_.size();
    const float h = std::max(boundsOf(rest).radius(), 1e-3f);  // the method is affine in rest: any step is exact
    const float keep = 1e-6f * 2.0f * h;                        // smaller corrections are rounding
    std::vector<Vec3> dense(n * k, Vec3::Zero());
    std::vector<std::uint8_t> singular(n, 0);
    std::vector<Vec3> base(n), shifted(n), moved(n);
    AffineList world, m;
    for (std::size_t e = 0; e < k; ++e) {
        forwardKinematics(c.skeleton, examples_[e].pose, world);
        skinningTransforms(world, c.inverseBinds, m);
        auto skin = [&](std::span<const Vec3> in, std::vector<Vec3>& out) { method.skin({c, m, in}, {out, {}}, {}); };
        skin(rest, base);
        std::vector<Mat3> jacobian(n);
        for (int axis = 0; axis < 3; ++axis) {
            for (std::size_t v = 0; v < n; ++v) moved[v] = rest[v] + h * Vec3::Unit(axis);
            skin(moved, shifted);
            for (std::size_t v = 0; v < n; ++v) jacobian[v].col(axis) = (shifted[v] - base[v]) / h;
        }
        // correction = J^-1 (target - base); least squares where J is singular.
        auto solve = [&](std::size_t v, const Vec3& r) -> Vec3 {
            const Eigen::Matrix3d j = jacobian[v].cast<double>();
            const double scale = std::max(j.norm(), 1e-30);
            if (std::abs(j.determinant()) > 1e-6 * scale * scale * scale) return (j.inverse() * r.cast<double>()).cast<float>();
            singular[v] = 1;
            return Eigen::JacobiSVD<Eigen::Matrix3d>(j, Eigen::ComputeFullU | Eigen::ComputeFullV)
                .solve(r.cast<double>())
                .cast<float>();
        };
        for (std::size_t v = 0; v < n; ++v) dense[v * k + e] = solve(v, examples_[e].target[v] - base[v]);
        // A second pass: skin rest + correction and correct what rounding left.
        for (std::size_t v = 0; v < n; ++v) moved[v] = rest[v] + dense[v * k + e];
        skin(moved, shifted);
        for (std::size_t v = 0; v < n; ++v) dense[v * k + e] += solve(v, examples_[e].target[v] - shifted[v]);
    }
    auto result = std::make_unique<Corrections>();
    for (std::size_t v = 0; v < n; ++v) {
        bool moves = false;
        for (std::size_t e = 0; e < k; ++e) moves = moves || dense[v * k + e].norm() > keep;
        if (moves) result->vertices.push_back(static_cast<std::uint32_t>(v));
    }
    // By blocks of the packed layout, each example only where it moves a vertex, in the
    // fewest bytes that keep every vertex within `keep` (appendBlockEntry).
    result->rounding = keep;
    const PackedSkin& packed = *packedSkin(c);  // its slots, which may not be mesh order
    const std::size_t blockCount = std::size_t(packed.blockCount());
    float delta[kPackedBlockFloats];
    bool real[kPackedLanes];
    for (std::size_t b = 0; b < blockCount; ++b) {
        bool any = false;
        for (std::size_t e = 0; e < k; ++e) {
            bool moves = false;
            for (std::size_t l = 0; l < kPackedLanes; ++l) {
                const std::size_t v = vertexOfLane(packed, b, l);
                real[l] = v < n;
                const Vec3 d = real[l] ? dense[v * k + e] : Vec3::Zero();
                moves = moves || d.norm() > keep;
                for (int row = 0; row < 3; ++row) delta[row * kPackedLanes + l] = d[row];
            }
            if (!moves) continue;
            any = true;
            appendBlockEntry(static_cast<std::uint32_t>(e), delta, real, keep, *result);
        }
        if (!any) continue;
        result->blocks.push_back(static_cast<std::uint32_t>(b));
        result->uniformBegin.push_back(static_cast<std::uint32_t>(result->uniformExample.size()));
        result->byteBegin.push_back(static_cast<std::uint32_t>(result->byteExample.size()));
        result->quantizedBegin.push_back(static_cast<std::uint32_t>(result->quantizedExample.size()));
        result->floatBegin.push_back(static_cast<std::uint32_t>(result->floatExample.size()));
    }
    result->unreachable = static_cast<int>(std::count(singular.begin(), singular.end(), 1));
    slot = std::move(result);
    return *slot;
}

PoseSpaceDeformerPtr loadPoseSpaceDeformer(const std::string& path, CharacterPtr character) {
    const PsdFile file = readPsd(path);
    std::vector<PsdExample> examples;
    for (const PsdFileExample& fe : file.examples) {
        PsdExample e;
        e.pose = readPose(fe.pose, character->skeleton);
        const Mesh target = readObj(fe.mesh);
        if (target.vertexCount() != character->mesh.vertexCount())
            throw InputError(path, fe.line, fe.mesh + " has " + std::to_string(target.vertexCount()) +
                                                " vertices, the character " + std::to_string(character->mesh.vertexCount()));
        e.target = target.positions;
        e.source = path;
        e.line = fe.line;
        examples.push_back(std::move(e));
    }
    std::vector<int> joints;
    for (const std::string& name : file.joints) {
        int j = character->skeleton.find(name);
        if (j < 0) {
            std::size_t used = 0;
            try {
                j = std::stoi(name, &used);
            } catch (const std::exception&) {
                used = 0;
            }
            if (used == 0 || used != name.size() || j < 0 || j >= character->skeleton.size())
                throw InputError(path, file.jointsLine, "no joint '" + name + "' (a name or an index 0.." +
                                                            std::to_string(character->skeleton.size() - 1) + ")");
        }
        if (std::find(joints.begin(), joints.end(), j) == joints.end()) joints.push_back(j);
    }
    return std::make_shared<const PoseSpaceDeformer>(std::move(character), std::move(examples), std::move(joints));
}

}  // namespace marionette
