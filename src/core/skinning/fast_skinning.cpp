#include "core/skinning/fast_skinning.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "core/skinning/dual_quaternion.hpp"
#include "core/skinning/kernels/kernel_args.hpp"

namespace marionette {

using namespace skinning_detail;

const char* simdLevelName(SimdLevel level) {
    switch (level) {
        case SimdLevel::Sse2: return "sse2";
        case SimdLevel::Avx2: return "avx2";
        case SimdLevel::Avx512: return "avx512";
        case SimdLevel::Best: return simdLevelName(bestSimdLevel());
    }
    return "?";
}

bool simdLevelSupported(SimdLevel level) {
    switch (level) {
        case SimdLevel::Sse2: return true;  // the x86-64 baseline
        case SimdLevel::Avx2: return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
        case SimdLevel::Avx512: return __builtin_cpu_supports("avx512f");
        case SimdLevel::Best: return true;
    }
    return false;
}

SimdLevel bestSimdLevel() {
    static const SimdLevel best = simdLevelSupported(SimdLevel::Avx512) ? SimdLevel::Avx512
                                  : simdLevelSupported(SimdLevel::Avx2) ? SimdLevel::Avx2
                                                                        : SimdLevel::Sse2;
    return best;
}

namespace {

BlockKernel kernelFor(SimdLevel level) {
    if (level == SimdLevel::Best || !simdLevelSupported(level)) level = bestSimdLevel();
    switch (level) {
        case SimdLevel::Avx512: return skinBlocksAvx512;
        case SimdLevel::Avx2: return skinBlocksAvx2;
        default: return skinBlocksSse2;
    }
}

// CoR's hemisphere rows (kernel_args.hpp): one per joint, for skeletons small enough.
int corHemisphereRows(int joints) { return joints <= kCorPaletteJoints ? joints : 0; }

// The quaternion dot of joints a and b in the table's rows kLbsRows.. (w, x, y, z, each
// `stride` apart). Plain products and sums (std::fma would be a library call in this file,
// built for the x86-64 baseline), the same for the hemisphere rows and the pair test.
float corQuaternionDot(const float* w, int stride, int a, int b) {
    const float *x = w + stride, *y = x + stride, *z = y + stride;
    return w[a] * w[b] + x[a] * x[b] + y[a] * y[b] + z[a] * z[b];
}

void negateCorQuaternion(float* w, int stride, int j) {
    for (int r = 0; r < 4; ++r) w[r * stride + j] = -w[r * stride + j];
}

// First turns the joints' quaternions (q and -q are the same rotation, and CoR's blend does
// not change when a joint's sign does) so that the pairs that share a vertex have dots
// >= 0 where signs can do it: in sharedPairs' breadth-first order (cor_centers.hpp), each
// joint reached for the first time is turned to the hemisphere of the joint it is reached
// from, and each pair after that is checked. Empty sharedPairs: every pair counts, all
// turned to joint 0's hemisphere. Then row kCorRows + j, entry h: q_j . q_h's sign bit alone
// (+0 or -0), which the kernel xors into the weight, in a loop over h that the compiler can
// vectorize: J^2 dot products a frame (324 for an 18-joint rig). The kernel's row path sums
// its own dot with FMAs, so the two may round a dot of about 1e-7 differently: a vertex
// whose joints are that close to antipodal may take either sign, as the blend is
// discontinuous there anyway. Returns whether no pair that counts has a negative dot: then
// no vertex flips any weight and the kernel skips the signs (kernel_args.hpp,
// corOneHemisphere).
bool fillCorHemisphereRows(int joints, int stride, std::span<const std::int32_t> sharedPairs, std::vector<float>& table) {
    float* w = table.data() + static_cast<std::size_t>(kLbsRows) * stride;
    bool pairsAgree = true;
    if (sharedPairs.empty()) {
        for (int j = 1; j < joints; ++j)
            if (corQuaternionDot(w, stride, j, 0) < 0.0f) negateCorQuaternion(w, stride, j);
    } else {
        thread_local std::vector<std::uint8_t> reached;
        reached.assign(joints, 0);
        for (std::size_t i = 0; i + 1 < sharedPairs.size(); i += 2) {
            const int a = sharedPairs[i], b = sharedPairs[i + 1];
            reached[a] = 1;  // the first joint of its group, if nothing reached it before
            const bool negative = corQuaternionDot(w, stride, a, b) < 0.0f;
            if (reached[b]) {
                pairsAgree &= !negative;
            } else {
                if (negative) negateCorQuaternion(w, stride, b);
                reached[b] = 1;
            }
        }
    }
    bool anyNegative = false;
    for (int j = 0; j < corHemisphereRows(joints); ++j) {
        float* row = table.data() + static_cast<std::size_t>(kCorRows + j) * stride;
        for (int h = 0; h < joints; ++h) {
            row[h] = std::copysign(0.0f, corQuaternionDot(w, stride, j, h));
            anyNegative |= std::signbit(row[h]);
        }
    }
    return corHemisphereRows(joints) > 0 && (sharedPairs.empty() ? !anyNegative : pairsAgree);
}

// One row per transform element, one entry per joint, zero-padded.
// Returns, for CoR, fillCorHemisphereRows's answer (false for the other methods).
bool fillJointTable(BlendKind blend, std::span<const Affine> m, std::span<const std::int32_t> corSharedPairs,
                    std::vector<float>& table, int& stride) {
    const int joints = static_cast<int>(m.size());
    // Whole 32-entry chunks: the AVX-512 permutes read 32 joints at a time.
    stride = std::max(1, (joints + 31) / 32) * 32;
    const int rows = blend == BlendKind::LinearBlend ? kLbsRows : blend == BlendKind::DualQuaternion ? kDqsRows
                                                                  : kCorRows + corHemisphereRows(joints);
    table.assign(static_cast<std::size_t>(rows) * stride, 0.0f);
    for (int j = 0; j < joints; ++j) {
        if (blend != BlendKind::DualQuaternion) {
            const float* col = m[j].matrix().data();  // column-major 4x4
            for (int c = 0; c < 4; ++c)
                for (int r = 0; r < 3; ++r) table[static_cast<std::size_t>(c * 3 + r) * stride + j] = col[c * 4 + r];
        }
        if (blend == BlendKind::CenterOfRotation) {
            // The rotation of M_j's rigid part, as DQS takes it (scale dropped).
            const Quat q = dualQuatFromTransform(m[j]).real;
            const float e[4] = {q.w(), q.x(), q.y(), q.z()};
            for (int r = 0; r < 4; ++r) table[static_cast<std::size_t>(kLbsRows + r) * stride + j] = e[r];
        } else if (blend == BlendKind::DualQuaternion) {
            const DualQuat dq = dualQuatFromTransform(m[j]);
            const float e[8] = {dq.real.w(), dq.real.x(), dq.real.y(), dq.real.z(),
                                dq.dual.w(), dq.dual.x(), dq.dual.y(), dq.dual.z()};
            for (int r = 0; r < 8; ++r) table[static_cast<std::size_t>(r) * stride + j] = e[r];
        }
    }
    return blend == BlendKind::CenterOfRotation && fillCorHemisphereRows(joints, stride, corSharedPairs, table);
}

// LBS's matrices joint by joint, 16 floats each (the table's 12 elements, then zeros), in
// 64-byte aligned storage: one cache line a joint, for blendWholeMatrices (kernel_args.hpp).
float* fillJointMatrices(std::span<const Affine> m, std::vector<float>& storage) {
    storage.assign(m.size() * 16 + 16, 0.0f);
    const auto misalignment = reinterpret_cast<std::uintptr_t>(storage.data()) % 64;
    float* rows = storage.data() + (misalignment ? (64 - misalignment) / sizeof(float) : 0);
    for (std::size_t j = 0; j < m.size(); ++j) {
        const float* col = m[j].matrix().data();  // column-major 4x4
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 3; ++r) rows[16 * j + static_cast<std::size_t>(c * 3 + r)] = col[c * 4 + r];
    }
    return rows;
}

// CoR's palettes read each joint's quaternion from the 4 floats after its matrix in the
// same line (cor_kernel_body.inl): copied from the table's rows kLbsRows.. .
void fillCorQuaternions(const std::vector<float>& table, int stride, std::size_t joints, float* rows) {
    for (std::size_t j = 0; j < joints; ++j)
        for (int r = 0; r < 4; ++r) rows[16 * j + kLbsRows + r] = table[static_cast<std::size_t>(kLbsRows + r) * stride + j];
}

// How far ahead LBS asks for its blocks' data (kernel_body.inl) when a call's data do not
// fit in the last-level cache, and so come from memory on every call. Measured on the AMD
// EPYC of docs/performance.md (thread CPU time, distances alternated call by call): at 1M
// vertices (80 MB) 4 to 8 blocks ahead took 6-7% less time than none, and on a quiet
// machine `bench skin` at 8 beat 4 in each of 7 alternating pairs (1.70-1.86 ns a vertex
// against 1.80-1.90; 12 was no better than 8, 16 worse); at 13k to 100k vertices, in the
// caches, any distance took 3-6% more, so those calls ask for nothing.
constexpr std::size_t kPrefetchBlocks = 8;

// Whether the bytes an LBS call streams, roughly (the rows, the rest and output x y z sets),
// exceed a last-level cache: 32 MiB, one Zen core complex's L3. (sysconf's figure is no
// guide: on the machine above it reports 384 MiB, the whole socket's, which no core sees.)
constexpr std::size_t kLastLevelCacheBytes = std::size_t{32} << 20;
bool outgrowsLastLevelCache(const PackedSkin& packed, bool normals) {
    const std::size_t sets = packed.positions().size() * sizeof(float) * (normals ? 4 : 2);
    return packed.paddedInfluences() * (sizeof(std::int32_t) + sizeof(float)) + sets > kLastLevelCacheBytes;
}

// Blocks per thread below which waking another thread costs more than it saves.
constexpr std::size_t kBlocksPerTask = 128;

}  // namespace

void skinPacked(const PackedSkin& packed, BlendKind blend, std::span<const Affine> skinTransforms,
                std::span<Vec3> positions, std::span<Vec3> normals, const SkinOptions& options,
                std::span<const float> restPositions, std::span<const float> centers,
                std::span<const std::int32_t> corSharedJointPairs) {
    const auto vertices = static_cast<std::size_t>(packed.vertexCount());
    if (static_cast<int>(skinTransforms.size()) < packed.requiredJoints())
        throw std::invalid_argument("skin: " + std::to_string(skinTransforms.size()) + " joint transforms, the weights use " +
                                    std::to_string(packed.requiredJoints()));
    if (positions.size() != vertices || (!normals.empty() && normals.size() != vertices))
        throw std::invalid_argument("skin: outputs of " + std::to_string(positions.size()) + " positions and " +
                                    std::to_string(normals.size()) + " normals for " + std::to_string(vertices) +
                                    " vertices");
    if (!normals.empty() && !packed.hasNormals())
        throw std::invalid_argument("skin: normals asked of a positions-only PackedSkin");
    if (!restPositions.empty() && restPositions.size() != packed.positions().size())
        throw std::invalid_argument("skin: replacement rest positions are not in the packed layout");
    if (blend == BlendKind::CenterOfRotation && centers.size() != packed.positions().size())
        throw std::invalid_argument("skin: centers of rotation are missing or not in the packed layout");
    if (vertices == 0) return;

    thread_local std::vector<float> table;
    KernelArgs a;
    a.corOneHemisphere = fillJointTable(blend, skinTransforms, corSharedJointPairs, table, a.tableStride);
    a.method = blend == BlendKind::LinearBlend      ? KernelMethod::LinearBlend
               : blend == BlendKind::DualQuaternion ? KernelMethod::DualQuaternion
                                                    : KernelMethod::CenterOfRotation;
    a.blockRow = packed.blockRows().data();
    a.joints = packed.joints().data();
    a.weights = packed.weights().data();
    const bool palettes = blend == BlendKind::LinearBlend ||
                          (blend == BlendKind::CenterOfRotation && corHemisphereRows(static_cast<int>(skinTransforms.size())) > 0);
    if (palettes && !packed.paletteJoints().empty()) {
        a.paletteRow = packed.paletteRows().data();
        a.paletteJoints = packed.paletteJoints().data();
        a.paletteWeights = packed.paletteWeights().data();
    }
    a.bindPositions = restPositions.empty() ? packed.positions().data() : restPositions.data();
    a.bindNormals = normals.empty() ? nullptr : packed.normals().data();
    a.centers = blend == BlendKind::CenterOfRotation ? centers.data() : nullptr;
    a.table = table.data();
    a.jointCount = static_cast<int>(skinTransforms.size());
    thread_local std::vector<float> jointMatrices;
    if (blend == BlendKind::LinearBlend) a.jointMatrices = fillJointMatrices(skinTransforms, jointMatrices);
    if (a.paletteRow && blend == BlendKind::CenterOfRotation) {
        float* rows = fillJointMatrices(skinTransforms, jointMatrices);
        fillCorQuaternions(table, a.tableStride, skinTransforms.size(), rows);
        a.jointMatrices = rows;
    }
    a.vertexCount = vertices;
    a.outPositions = positions.data()->data();
    a.outNormals = normals.empty() ? nullptr : normals.data()->data();
    a.vertexOfSlot = packed.permuted() ? packed.slotVertices().data() : nullptr;
    if (blend == BlendKind::LinearBlend && outgrowsLastLevelCache(packed, !normals.empty()))
        a.prefetchBlocks = kPrefetchBlocks;

    const BlockKernel kernel = kernelFor(options.simd);
    ThreadPool& pool = options.pool ? *options.pool : ThreadPool::shared();
    const std::size_t blocks = static_cast<std::size_t>(packed.blockCount());
    const int threads = options.maxThreads > 0 ? std::min(options.maxThreads, pool.threadCount()) : pool.threadCount();
    const std::size_t grain = std::max(kBlocksPerTask, (blocks + threads - 1) / threads);
    pool.parallelFor(blocks, grain, [&](std::size_t b0, std::size_t b1) { kernel(a, b0, b1); });
}

}  // namespace marionette
