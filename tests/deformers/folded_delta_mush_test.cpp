// The folded delta mush (the `mush` method's kernel) against DeltaMush::apply, the
// reference that smooths the LBS result pass by pass: on the course models and a tube rig,
// bent, with normals, on every instruction set and on several threads; and with pose-space
// offsets.
#include <gtest/gtest.h>

#include "core/pose/forward_kinematics.hpp"
#include "core/skinning/folded_delta_mush.hpp"
#include "core/skinning/tube_rig.hpp"
#include "test_support.hpp"

using namespace marionette;

namespace {

AffineList bentTransforms(const Character& c) {
    Pose pose = Pose::rest(c.skeleton);
    for (int j = 1; j < c.skeleton.size(); ++j)
        setJointEuler(c.skeleton, pose, j, Vec3(0.5f * std::sin(float(j)), 0.4f, -0.6f * std::cos(float(j))));
    AffineList world, m;
    forwardKinematics(c.skeleton, pose, world);
    skinningTransforms(world, c.inverseBinds, m);
    return m;
}

// The largest distance between folded and reference positions, over the bounding box's
// diagonal, and the largest angle between their normals (radians).
struct Gap {
    double position = 0, normal = 0;
};

Gap compare(const Character& c, const AffineList& m, const SkinOptions& options, std::span<const Vec3> offsets = {},
            float prune = FoldedDeltaMush::kDefaultPrune) {
    const auto mush = deltaMush(c);
    std::vector<Vec3> lbs, ref(lbs.size()), refN;
    skinCharacter(method("lbs"), c, m, lbs);
    ref.resize(lbs.size());
    refN.resize(lbs.size());
    mush->apply(lbs, ref, refN, offsets, {});
    const FoldedDeltaMush folded(mush, c.mesh, c.weights, prune);
    std::vector<Vec3> p(lbs.size()), n(lbs.size());
    folded.apply(m, p, n, offsets, options);
    const double diagonal = 2.0 * boundsOf(c.mesh.positions).radius();
    Gap gap;
    for (std::size_t v = 0; v < p.size(); ++v) {
        gap.position = std::max(gap.position, double((p[v] - ref[v]).norm()) / diagonal);
        gap.normal = std::max(gap.normal, double(std::acos(std::clamp(n[v].dot(refN[v]), -1.0f, 1.0f))));
    }
    return gap;
}

CharacterPtr tube() {
    TubeRigSpec spec;
    spec.joints = 6;
    spec.influences = 3;
    spec.rings = 60;
    spec.sides = 24;
    return makeTubeRig(spec);
}

}  // namespace

TEST(FoldedDeltaMush, MatchesTheReferenceOnTheCourseModels) {
    SKIP_WITHOUT_COURSE_DATA();
    for (int model = 1; model <= 4; ++model) {
        const CharacterPtr c = loadCourseModel(model);
        // All threads (the stages one after the other) and one (interleaved, chunk by chunk).
        for (int threads : {0, 1}) {
            SkinOptions options;
            options.maxThreads = threads;
            const Gap gap = compare(*c, bentTransforms(*c), options);
            // Measured: at most 7e-6 of the diagonal and 1.1e-3 radians (0.06 degrees).
            EXPECT_LE(gap.position, 1.5e-5) << "Model" << model << ", threads " << threads;
            EXPECT_LE(gap.normal, 2e-3) << "Model" << model << ", threads " << threads;
        }
    }
}

TEST(FoldedDeltaMush, MatchesTheReferenceOnEveryInstructionSetAndThreadCount) {
    const CharacterPtr c = tube();
    const AffineList m = bentTransforms(*c);
    ThreadPool pool(3);
    for (SimdLevel simd : {SimdLevel::Sse2, SimdLevel::Avx2, SimdLevel::Avx512})
        for (int threads : {1, 3}) {
            SkinOptions options;
            options.simd = simd;
            options.pool = &pool;
            options.maxThreads = threads;
            const Gap gap = compare(*c, m, options);
            EXPECT_LE(gap.position, 1.5e-5) << simdLevelName(simd) << " " << threads;
            EXPECT_LE(gap.normal, 2e-3) << simdLevelName(simd) << " " << threads;
        }
}

// A tube whose rings are 128 vertices round: most vertex blocks are runs of a ring (all but
// the two a ring that wrap round), whose points the frames read and write as runs, and its
// vertex order follows the surface, so apply interleaves the blend and the frames band by
// band (with several threads, each part's first blocks after the others). The rest pose
// goes first, so that smoothed positions left from it in the reused buffers would show if
// a band were read before its blend.
TEST(FoldedDeltaMush, RunsAndBandsMatchTheReferenceOnEveryInstructionSetAndThreadCount) {
    TubeRigSpec spec;
    spec.joints = 6;
    spec.influences = 3;
    spec.rings = 80;
    spec.sides = 128;
    const CharacterPtr c = makeTubeRig(spec);
    const auto mush = deltaMush(*c);
    const FoldedDeltaMush folded(mush, c->mesh, c->weights);
    ASSERT_GT(folded.runBlockShare(), 0.5);
    ASSERT_TRUE(folded.banded());
    const AffineList rest(c->skeleton.size(), Affine::Identity()), m = bentTransforms(*c);
    std::vector<Vec3> lbs, ref, refN;
    skinCharacter(method("lbs"), *c, m, lbs);
    ref.resize(lbs.size());
    refN.resize(lbs.size());
    mush->apply(lbs, ref, refN, {}, {});
    const double diagonal = 2.0 * boundsOf(c->mesh.positions).radius();
    ThreadPool pool(3);
    for (SimdLevel simd : {SimdLevel::Sse2, SimdLevel::Avx2, SimdLevel::Avx512})
        for (int threads : {1, 2, 3}) {
            SkinOptions options;
            options.simd = simd;
            options.pool = &pool;
            options.maxThreads = threads;
            std::vector<Vec3> p(lbs.size()), n(lbs.size());
            folded.apply(rest, p, n, {}, options);
            folded.apply(m, p, n, {}, options);
            double position = 0, normal = 0;
            for (std::size_t v = 0; v < p.size(); ++v) {
                position = std::max(position, double((p[v] - ref[v]).norm()) / diagonal);
                normal = std::max(normal, double(std::acos(std::clamp(n[v].dot(refN[v]), -1.0f, 1.0f))));
            }
            EXPECT_LE(position, 1.5e-5) << simdLevelName(simd) << " " << threads;
            EXPECT_LE(normal, 2e-3) << simdLevelName(simd) << " " << threads;
        }
}

TEST(FoldedDeltaMush, WithoutPruningItIsTheReferenceToFloatRounding) {
    const CharacterPtr c = tube();
    const AffineList m = bentTransforms(*c);
    const auto mush = deltaMush(*c);
    std::vector<Vec3> lbs, ref;
    skinCharacter(method("lbs"), *c, m, lbs);
    ref.resize(lbs.size());
    mush->apply(lbs, ref, {}, {}, {});
    const FoldedDeltaMush exact(mush, c->mesh, c->weights, 0.0f);
    std::vector<Vec3> p(lbs.size());
    exact.apply(m, p, {}, {}, {});
    const double diagonal = 2.0 * boundsOf(c->mesh.positions).radius();
    for (std::size_t v = 0; v < p.size(); ++v) ASSERT_LE((p[v] - ref[v]).norm(), 2e-6 * diagonal) << v;
    // Pruning keeps fewer entries than LBS's influences smoothed ten times.
    const FoldedDeltaMush pruned(mush, c->mesh, c->weights);
    EXPECT_LT(pruned.meanEntries(), exact.meanEntries());
}

// The frame stage takes each vertex's normal from its ring of neighbors, as chains; fans
// that are not one consistently oriented disc (holes, flipped triangles, triangles that
// touch the surface at one vertex or one edge only) must still sum what the reference's
// faces sum.
TEST(FoldedDeltaMush, FansWithHolesFlipsAndStrayTrianglesMatchTheReference) {
    const CharacterPtr c = tube();
    Mesh mesh = c->mesh;
    const std::size_t n = mesh.positions.size(), faces = mesh.triangles.size();
    std::vector<Triangle> triangles;
    for (std::size_t t = 0; t < faces; ++t) {
        if (t % 11 == 3) continue;                              // holes: open fans
        Triangle tri = mesh.triangles[t];
        if (t % 7 == 2) std::swap(tri[1], tri[2]);              // flipped: chains break there
        triangles.push_back(tri);
    }
    for (std::uint32_t v = 0; v + 200 < n; v += 97)              // a vertex in two fans (a bowtie)
        triangles.push_back({v, std::uint32_t(v + 150), std::uint32_t(v + 200)});
    triangles.push_back(mesh.triangles[5]);                      // a face twice
    mesh.triangles = triangles;
    const AffineList m = bentTransforms(*c);
    std::vector<Vec3> lbs;
    skinCharacter(method("lbs"), *c, m, lbs);
    const auto mush = std::make_shared<const DeltaMush>(mesh);
    std::vector<Vec3> ref(n), refN(n), p(n), pn(n);
    mush->apply(lbs, ref, refN, {}, {});
    const double diagonal = 2.0 * boundsOf(mesh.positions).radius();
    for (SimdLevel simd : {SimdLevel::Sse2, SimdLevel::Avx512}) {
        SkinOptions options;
        options.simd = simd;
        FoldedDeltaMush(mush, mesh, c->weights, 0.0f).apply(m, p, pn, {}, options);
        for (std::size_t v = 0; v < n; ++v) {
            ASSERT_LE((p[v] - ref[v]).norm(), 2e-6 * diagonal) << simdLevelName(simd) << " vertex " << v;
            ASSERT_GE(pn[v].dot(refN[v]), std::cos(2e-3f)) << simdLevelName(simd) << " vertex " << v;
        }
    }
}

TEST(FoldedDeltaMush, CarriesRestOffsetsAsTheReferenceDoes) {
    const CharacterPtr c = tube();
    std::vector<Vec3> offsets(c->mesh.positions.size(), Vec3::Zero());
    for (std::size_t v = 0; v < offsets.size(); v += 7) offsets[v] = Vec3(0.01f, -0.02f, 0.015f);
    const Gap gap = compare(*c, bentTransforms(*c), {}, offsets);
    EXPECT_LE(gap.position, 1.5e-5);
}

TEST(FoldedDeltaMush, RejectsTooFewTransformsAndWrongSpans) {
    const CharacterPtr c = tube();
    const auto folded = foldedDeltaMush(*c);
    const AffineList m = bentTransforms(*c);
    std::vector<Vec3> p(c->mesh.positions.size()), shortSpan(3);
    EXPECT_THROW(folded->apply(std::span<const Affine>(m).first(2), p, {}, {}, {}), std::invalid_argument);
    EXPECT_THROW(folded->apply(m, shortSpan, {}, {}, {}), std::invalid_argument);
    EXPECT_NO_THROW(folded->apply(m, p, {}, {}, {}));
}

