// Every kernel (each SIMD level this CPU runs, LBS and DQS, with and without normals, one
// and several threads) matches the double-precision reference within 1e-5, on the course
// models and on random rigs of awkward sizes.
#include <gtest/gtest.h>

#include <string>

#include "core/io/asset_spec.hpp"
#include "core/pose/forward_kinematics.hpp"
#include "core/skinning/reference_skinning.hpp"
#include "core/skinning/fast_skinning.hpp"
#include "core/skinning/random_rig.hpp"
#include "core/skinning/tube_rig.hpp"
#include "core/skinning/scalar_skinning.hpp"
#include "double_reference.hpp"
#include "test_support.hpp"

using namespace marionette;
using marionette::reference::ReferenceResult;

namespace {

constexpr double kTolerance = 1e-5;

std::vector<SimdLevel> supportedLevels() {
    std::vector<SimdLevel> out;
    for (SimdLevel l : {SimdLevel::Sse2, SimdLevel::Avx2, SimdLevel::Avx512})
        if (simdLevelSupported(l)) out.push_back(l);
    return out;
}

struct Problem {
    std::string name;
    std::vector<Vec3> positions, normals;
    SkinWeights weights;
    AffineList transforms;
};

double maxError(const std::vector<Vec3>& got, const std::vector<Eigen::Vector3d>& want, int& worst,
                const std::vector<double>* conditioning = nullptr) {
    double err = 0.0;
    for (std::size_t v = 0; v < want.size(); ++v) {
        double e = (got[v].cast<double>() - want[v]).cwiseAbs().maxCoeff();
        // A normalized normal is only as exact as the blended normal is long: float rounding
        // of a short blended vector grows by 1/length when it is normalized.
        if (conditioning) e *= std::min(1.0, (*conditioning)[v]);
        if (e > err) {
            err = e;
            worst = static_cast<int>(v);
        }
    }
    return err;
}

void expectMatches(const Problem& pb, BlendKind method, PackedSkin::SlotOrder order = PackedSkin::SlotOrder::Auto) {
    const ReferenceResult ref = method == BlendKind::LinearBlend
                                    ? reference::linearBlendDouble(pb.positions, pb.normals, pb.weights, pb.transforms)
                                    : reference::dualQuaternionDouble(pb.positions, pb.normals, pb.weights, pb.transforms);
    const PackedSkin packed(pb.positions, pb.normals, pb.weights, order);
    if (order == PackedSkin::SlotOrder::ByJointSet) ASSERT_TRUE(packed.permuted()) << pb.name;
    ThreadPool pool(3);
    for (SimdLevel level : supportedLevels()) {
        for (int threads : {1, 3}) {
            SkinOptions opt;
            opt.pool = &pool;
            opt.maxThreads = threads;
            opt.simd = level;
            const std::string what = pb.name + " " + (method == BlendKind::LinearBlend ? "lbs" : "dqs") + " " + simdLevelName(level) + " " +
                                     std::to_string(threads) + " threads" + (packed.permuted() ? ", slots by joint set" : "");
            std::vector<Vec3> pos, nor, posOnly;
            skinVectors(packed, method, pb.transforms, pos, &nor, opt);
            skinVectors(packed, method, pb.transforms, posOnly, nullptr, opt);
            ASSERT_EQ(pos.size(), ref.positions.size()) << what;
            int worst = -1;
            EXPECT_LE(maxError(pos, ref.positions, worst), kTolerance) << what << ", positions, vertex " << worst;
            EXPECT_LE(maxError(posOnly, ref.positions, worst), kTolerance) << what << ", positions only, vertex " << worst;
            EXPECT_LE(maxError(nor, ref.normals, worst, &ref.blendedNormalLength), kTolerance)
                << what << ", normals, vertex " << worst;
        }
    }
}

Problem courseProblem(int model) {
    const CharacterPtr c = loadCourseModel(model);
    Problem pb;
    pb.name = "Model" + std::to_string(model);
    pb.positions = c->mesh.positions;
    vertexNormals(c->mesh.positions, c->mesh.triangles, pb.normals);
    pb.weights = c->weights;
    // A strong pose: every joint rotated, so every influence matters.
    Pose pose = Pose::rest(c->skeleton);
    for (int j = 0; j < c->skeleton.size(); ++j)
        setJointEuler(c->skeleton, pose, j, Vec3(0.3f + 0.05f * j, -0.4f + 0.03f * j, 0.7f - 0.06f * j));
    AffineList world;
    forwardKinematics(c->skeleton, pose, world);
    skinningTransforms(world, c->inverseBinds, pb.transforms);
    return pb;
}

Problem randomProblem(int vertices, int influences, int joints) {
    RandomRig rig = makeRandomRig(vertices, influences, joints, 7u + static_cast<std::uint32_t>(joints));
    Problem pb{"random " + std::to_string(vertices) + "x" + std::to_string(influences) + " J" + std::to_string(joints),
               std::move(rig.positions), std::move(rig.normals), std::move(rig.weights), std::move(rig.skinTransforms)};
    return pb;
}

}  // namespace

TEST(KernelsMatchReference, CourseModelsLbs) {
    SKIP_WITHOUT_COURSE_DATA();
    for (int m = 1; m <= 4; ++m) expectMatches(courseProblem(m), BlendKind::LinearBlend);
}

TEST(KernelsMatchReference, CourseModelsDqs) {
    SKIP_WITHOUT_COURSE_DATA();
    for (int m = 1; m <= 4; ++m) expectMatches(courseProblem(m), BlendKind::DualQuaternion);
}

// Model1's smooth, padded weights through the whole-matrix path: given more transforms than
// it uses (40 and 200, past the permutes), its blocks without a palette are read as whole
// matrices, the others through their palettes.
TEST(KernelsMatchReference, Model1WithManyTransformsThroughWholeMatrices) {
    SKIP_WITHOUT_COURSE_DATA();
    Problem pb = courseProblem(1);
    const PackedSkin packed(pb.positions, pb.normals, pb.weights);
    ASSERT_GT(packed.paletteBlockCount(), 0);
    ASSERT_LT(packed.paletteBlockCount(), packed.blockCount());
    const AffineList extra = randomRigidTransforms(200, 2.0f, 4);
    for (int joints : {40, 200}) {
        Problem more = pb;
        more.name += " with " + std::to_string(joints) + " transforms";
        more.transforms.insert(more.transforms.end(), extra.begin(), extra.begin() + (joints - static_cast<int>(pb.transforms.size())));
        expectMatches(more, BlendKind::LinearBlend);
    }
}

// Joint counts on both sides of each fetch path's limit (8, 16, 32, 128 joints) and vertex
// counts that leave partial blocks and partial SIMD steps.
TEST(KernelsMatchReference, RandomRigs) {
    const int shapes[][3] = {{1, 1, 1},     {5, 2, 3},     {17, 4, 8},    {333, 4, 9},  {1000, 3, 16},
                             {1001, 8, 17}, {2050, 4, 32}, {999, 13, 33}, {4097, 6, 200}, {64, 20, 40}, {700, 5, 100}, {300, 4, 128}, {300, 4, 129}};
    for (const auto& s : shapes) {
        const Problem pb = randomProblem(s[0], s[1], s[2]);
        expectMatches(pb, BlendKind::LinearBlend);
        expectMatches(pb, BlendKind::DualQuaternion);
    }
}

// Arrays past a huge page (huge_pages.hpp): 200,000 vertices, every level and method.
TEST(KernelsMatchReference, RigBigEnoughForHugePages) {
    const Problem pb = randomProblem(200000, 4, 18);
    expectMatches(pb, BlendKind::LinearBlend);
    expectMatches(pb, BlendKind::DualQuaternion);
}

// Past the last-level cache (fast_skinning.cpp: over 32 MiB a call), LBS asks for its
// blocks' data ahead of them (kernel_body.inl): 500,000 vertices, 40 MB with normals, 24 MB
// without (no prefetch there), every level.
TEST(KernelsMatchReference, LbsPastTheLastLevelCache) {
    const Problem pb = randomProblem(500000, 4, 18);
    expectMatches(pb, BlendKind::LinearBlend);
}

// A long chain: 300 joints, far past the permutes' 128, yet each block of neighbouring
// vertices uses 2 to 4 of them, so LBS reads every block through its palette.
TEST(KernelsMatchReference, LongChainThroughPalettes) {
    TubeRigSpec spec;
    spec.joints = 300;
    spec.rings = 600;
    spec.sides = 12;
    spec.influences = 3;
    spec.boneLength = 0.01f;  // 3 units long: float rounding of its positions stays far under 1e-5
    spec.radius = 0.004f;
    const CharacterPtr c = makeTubeRig(spec);
    Problem pb{"chain J300", c->mesh.positions, {}, c->weights, randomRigidTransforms(300, 2.0f, 11)};
    vertexNormals(c->mesh.positions, c->mesh.triangles, pb.normals);
    const PackedSkin packed(pb.positions, pb.normals, pb.weights);
    EXPECT_EQ(packed.paletteBlockCount(), packed.blockCount());
    expectMatches(pb, BlendKind::LinearBlend);
    expectMatches(pb, BlendKind::DualQuaternion);
}

// Past 32 joints, AVX-512 LBS reads a block either through its palette or as whole matrices
// (kernel_args.hpp), whichever the packing found cheaper; here both kinds share one call: the first half's blocks use a
// few neighbouring joints (palettes), the second half's use random ones (whole matrices), with
// 1 to 8 influences a vertex (padded rows), a partial last block, and 203 joints.
TEST(KernelsMatchReference, WholeMatricesAndPalettesInOneCall) {
    constexpr int kJoints = 203, kVertices = 4099;
    const RandomRig rig = makeRandomRig(kVertices, 1, kJoints, 3);
    SkinWeights w;
    std::uint32_t state = 12345;
    const auto next = [&] { return state = state * 1664525u + 1013904223u; };
    for (int v = 0; v < kVertices; ++v) {
        std::vector<std::pair<std::uint32_t, float>> row;
        const int count = 1 + v % 8;
        for (int k = 0; k < count; ++k) {
            const std::uint32_t j = v < kVertices / 2 ? static_cast<std::uint32_t>((v / 16 + k % 3) % kJoints) : next() % kJoints;
            row.emplace_back(j, 0.1f + static_cast<float>(next() % 1000) / 1000.0f);
        }
        w.addRow(row);
    }
    normalizeRows(w, 0);
    Problem pb{"palettes and whole matrices J203", rig.positions, rig.normals, w, randomRigidTransforms(kJoints, 2.0f, 9)};
    const PackedSkin packed(pb.positions, pb.normals, pb.weights);
    EXPECT_GT(packed.paletteBlockCount(), 0);
    EXPECT_LT(packed.paletteBlockCount(), packed.blockCount());
    expectMatches(pb, BlendKind::LinearBlend);
    expectMatches(pb, BlendKind::DualQuaternion);
}

// Vertices in slots by joint set (PackedSkin::SlotOrder): every kernel writes each lane's
// vertex to its own place. Model1 takes that order by itself (its blocks then blend a third
// of the joints); random rigs are forced into it, with partial blocks, rows and palettes, and
// more than one 4096-vertex sorting window.
TEST(KernelsMatchReference, SlotsOrderedByJointSet) {
    const int shapes[][3] = {{5, 2, 3}, {1001, 8, 17}, {4099, 3, 6}, {999, 13, 33}, {700, 5, 100}, {300, 4, 129}};
    for (const auto& s : shapes) {
        const Problem pb = randomProblem(s[0], s[1], s[2]);
        expectMatches(pb, BlendKind::LinearBlend, PackedSkin::SlotOrder::ByJointSet);
        expectMatches(pb, BlendKind::DualQuaternion, PackedSkin::SlotOrder::ByJointSet);
    }
    SKIP_WITHOUT_COURSE_DATA();
    const Problem model1 = courseProblem(1);
    EXPECT_TRUE(PackedSkin(model1.positions, model1.normals, model1.weights).permuted());
    expectMatches(model1, BlendKind::LinearBlend);
    expectMatches(model1, BlendKind::DualQuaternion);
}

TEST(KernelsMatchReference, MixedInfluenceCountsInOneBlock) {
    // Rows of 1..9 influences side by side: narrow vertices are padded in their block.
    SkinWeights w;
    std::vector<Vec3> p, n;
    for (int v = 0; v < 40; ++v) {
        std::vector<std::pair<std::uint32_t, float>> row;
        for (int k = 0; k <= v % 9; ++k) row.emplace_back(static_cast<std::uint32_t>((v + 3 * k) % 12), 1.0f + k);
        w.addRow(row);
        p.emplace_back(0.1f * v, 1.0f - 0.05f * v, 0.3f);
        n.emplace_back(1.0f, 0.2f * (v % 5), -0.3f);
    }
    normalizeRows(w, 0);
    Problem pb{"mixed", p, n, w, randomRigidTransforms(12, 2.0f, 5)};
    expectMatches(pb, BlendKind::LinearBlend);
    expectMatches(pb, BlendKind::DualQuaternion);
}

// LBS renormalizes each blended normal with the kernels' invSqrtOrZero: unit length to
// within 1e-6 whether the joints shrink or grow the normals a thousandfold, and a zero rest
// normal stays exactly zero, not NaN, on every level. (A cheaper inverse square root must
// pass this too: AVX-512's rsqrt14 estimate alone is off by up to 6e-5 and fails it.)
TEST(KernelsMatchReference, LbsNormalsAreUnitAtAnyScaleAndZeroStaysZero) {
    for (const float scale : {1e-3f, 1.0f, 1e3f}) {
        Problem pb = randomProblem(1001, 4, 18);
        for (Affine& m : pb.transforms) m.linear() *= scale;
        for (std::size_t v = 0; v < pb.normals.size(); v += 7) pb.normals[v] = Vec3::Zero();
        const PackedSkin packed(pb.positions, pb.normals, pb.weights);
        for (SimdLevel level : supportedLevels()) {
            SkinOptions opt;
            opt.simd = level;
            std::vector<Vec3> pos, nor;
            skinVectors(packed, BlendKind::LinearBlend, pb.transforms, pos, &nor, opt);
            for (std::size_t v = 0; v < nor.size(); ++v) {
                const std::string what =
                    std::string(simdLevelName(level)) + " scale " + std::to_string(scale) + " vertex " + std::to_string(v);
                if (v % 7 == 0) {
                    ASSERT_EQ(nor[v], Vec3::Zero()) << what;
                } else {
                    ASSERT_NEAR(nor[v].norm(), 1.0f, 1e-6f) << what;
                }
            }
        }
    }
}

TEST(KernelsMatchReference, FastLbsAgreesWithTheAssignmentsReference) {
    SKIP_WITHOUT_COURSE_DATA();
    const Problem pb = courseProblem(2);
    std::vector<Vec3> fast, plain;
    skinVectors(PackedSkin(pb.positions, {}, pb.weights), BlendKind::LinearBlend, pb.transforms, fast);
    skinLinearBlendReference(pb.positions, pb.weights, pb.transforms, plain);
    ASSERT_EQ(fast.size(), plain.size());
    for (std::size_t v = 0; v < fast.size(); ++v) ASSERT_TRUE(fast[v].isApprox(plain[v], 1e-5f)) << v;
}

TEST(KernelsMatchReference, ScalarBaselineMatchesToo) {
    const Problem pb = randomProblem(500, 4, 20);
    const ReferenceResult ref = reference::linearBlendDouble(pb.positions, pb.normals, pb.weights, pb.transforms);
    std::vector<Vec3> pos, nor;
    skinLinearBlendScalar(pb.positions, pb.normals, pb.weights, pb.transforms, pos, &nor);
    int worst = -1;
    EXPECT_LE(maxError(pos, ref.positions, worst), kTolerance) << worst;
    EXPECT_LE(maxError(nor, ref.normals, worst, &ref.blendedNormalLength), kTolerance) << worst;
}

TEST(KernelsMatchReference, RejectsTooFewTransformsAndMissingNormals) {
    const Problem pb = randomProblem(20, 2, 10);
    const PackedSkin packed(pb.positions, {}, pb.weights);
    std::vector<Vec3> pos, nor;
    AffineList few(pb.transforms.begin(), pb.transforms.begin() + (packed.requiredJoints() - 1));
    EXPECT_THROW(skinVectors(packed, BlendKind::LinearBlend, few, pos), std::invalid_argument);
    EXPECT_THROW(skinVectors(packed, BlendKind::LinearBlend, pb.transforms, pos, &nor), std::invalid_argument);
}

TEST(KernelsMatchReference, Sse2IsAlwaysAvailable) {
    EXPECT_TRUE(simdLevelSupported(SimdLevel::Sse2));
    EXPECT_TRUE(simdLevelSupported(bestSimdLevel()));
    EXPECT_NE(bestSimdLevel(), SimdLevel::Best);
}
