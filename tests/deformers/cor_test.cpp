// Optimized centers of rotation: the precomputation against a plain O(vertices x triangles)
// evaluation of the paper's formula, and the kernel (each SIMD level, with and without
// normals, one and several threads) against a double-precision reference.
#include <gtest/gtest.h>

#include <random>

#include "core/pose/forward_kinematics.hpp"
#include "core/skinning/cor_centers.hpp"
#include "core/skinning/fast_skinning.hpp"
#include "core/skinning/random_rig.hpp"
#include "core/skinning/tube_rig.hpp"
#include "test_support.hpp"
#include "random_draws.hpp"

using namespace marionette;

namespace {

using Vec3d = Eigen::Vector3d;

// The paper's s(w_p, w_v), straight from its definition, over all ordered pairs j != k.
double similarity(const std::vector<double>& p, const std::vector<double>& v, double sigma) {
    double s = 0;
    for (std::size_t j = 0; j < p.size(); ++j)
        for (std::size_t k = 0; k < p.size(); ++k) {
            if (j == k) continue;
            const double d = p[j] * v[k] - p[k] * v[j];
            s += p[j] * p[k] * v[j] * v[k] * std::exp(-d * d / (sigma * sigma));
        }
    return s;
}

std::vector<double> denseRow(const SkinWeights& w, int v, int joints) {
    std::vector<double> row(joints, 0.0);
    for (auto i = w.offsets[v]; i < w.offsets[v + 1]; ++i) row[w.joints[i]] = w.weights[i];
    return row;
}

// Centers by brute force: every vertex against every triangle. nullopt: no center.
std::vector<std::optional<Vec3d>> bruteForceCenters(const Mesh& mesh, const SkinWeights& w, int joints) {
    std::vector<std::optional<Vec3d>> out;
    for (int i = 0; i < mesh.vertexCount(); ++i) {
        const auto wi = denseRow(w, i, joints);
        Vec3d num = Vec3d::Zero();
        double den = 0;
        for (const Triangle& t : mesh.triangles) {
            std::vector<double> wt(joints, 0.0);
            Vec3d c = Vec3d::Zero();
            for (std::uint32_t v : t) {
                const auto r = denseRow(w, int(v), joints);
                for (int j = 0; j < joints; ++j) wt[j] += r[j] / 3.0;
                c += mesh.positions[v].cast<double>() / 3.0;
            }
            const Vec3d a = mesh.positions[t[0]].cast<double>(), b = mesh.positions[t[1]].cast<double>(),
                        cc = mesh.positions[t[2]].cast<double>();
            const double area = 0.5 * (b - a).cross(cc - a).norm();
            const double s = similarity(wi, wt, 0.1);
            num += s * area * c;
            den += s * area;
        }
        if (den > 0) out.emplace_back(num / den);
        else out.emplace_back(std::nullopt);
    }
    return out;
}

// A small closed surface with tangled weights: a tube rig's mesh with random rows of 1 to 4
// joints out of 6.
CharacterPtr tangledBlob() {
    TubeRigSpec spec;
    spec.rings = 6;
    spec.sides = 7;
    auto c = std::make_shared<Character>(*makeTubeRig(spec));
    std::mt19937 rng(3);
    c->weights = {};
    for (int v = 0; v < c->mesh.vertexCount(); ++v) {
        std::vector<std::pair<std::uint32_t, float>> row;
        const int count = 1 + int(rng() % 4);
        for (int k = 0; k < count; ++k) {
            // Two statements: the order in which a call's arguments are evaluated is
            // unspecified (gcc goes right to left, clang left to right), and with both
            // drawn in one call each compiler tested other weights.
            const auto joint = std::uint32_t(rng() % 6);
            const float weight = 0.1f + float(rng() % 100) / 100.0f;
            row.emplace_back(joint, weight);
        }
        std::sort(row.begin(), row.end());
        row.erase(std::unique(row.begin(), row.end(), [](auto& a, auto& b) { return a.first == b.first; }), row.end());
        c->weights.addRow(row);
    }
    normalizeRows(c->weights, 0);
    return c;
}

// The fast precomputation against the formula: with weightBins = 0 it sums the formula's
// terms exactly, so only float rounding separates them (1e-5 of the size); `bins` > 0
// merges nearby weights, an approximation with its own, larger tolerance.
void expectCentersMatchBruteForce(const Character& c, int joints, int bins = 0, double tolerance = 1e-5) {
    CorOptions options;
    options.weightBins = bins;
    const CorCenters fast = computeCorCenters(c.mesh, c.weights, options);
    const auto slow = bruteForceCenters(c.mesh, c.weights, joints);
    ASSERT_EQ(fast.centers.size(), slow.size());
    const double size = 2.0 * boundsOf(c.mesh.positions).radius();
    int fallbacks = 0;
    for (std::size_t v = 0; v < slow.size(); ++v) {
        if (!slow[v]) {
            EXPECT_TRUE(fast.fallback[v]) << v;
            EXPECT_EQ(fast.centers[v], c.mesh.positions[v]) << "a fallback's center is the vertex itself";
        } else if (!fast.fallback[v]) {
            EXPECT_LE((fast.centers[v].cast<double>() - *slow[v]).norm(), tolerance * size) << v;
        }
        fallbacks += fast.fallback[v];
    }
    EXPECT_EQ(fast.fallbackCount, fallbacks);
}

// v' = R (v - p*) + LBS(p*), R the normalized blend of quaternions sign-aligned to the
// heaviest influence's (the lowest joint among equal weights), in double.
void corReference(const std::vector<Vec3>& p, const std::vector<Vec3>& n, const std::vector<Vec3>& centers,
                  const SkinWeights& w, const AffineList& m, std::vector<Vec3d>& positions, std::vector<Vec3d>& normals) {
    positions.clear();
    normals.clear();
    for (int v = 0; v < w.vertexCount(); ++v) {
        auto pivot = w.offsets[v];
        for (auto i = w.offsets[v]; i < w.offsets[v + 1]; ++i)
            if (w.weights[i] > w.weights[pivot]) pivot = i;
        auto rotationOf = [&](std::uint32_t j) {
            Eigen::Matrix3d r = m[j].linear().cast<double>();
            for (int col = 0; col < 3; ++col) r.col(col).normalize();
            return Eigen::Quaterniond(r).normalized();
        };
        Eigen::Vector4d q = Eigen::Vector4d::Zero();
        Eigen::Affine3d lbs;
        lbs.matrix().setZero();
        for (auto i = w.offsets[v]; i < w.offsets[v + 1]; ++i) {
            const Eigen::Quaterniond qj = rotationOf(w.joints[i]);
            const double sign = qj.coeffs().dot(rotationOf(w.joints[pivot]).coeffs()) < 0 ? -1.0 : 1.0;
            q += sign * w.weights[i] * qj.coeffs();
            lbs.matrix() += double(w.weights[i]) * m[w.joints[i]].matrix().cast<double>();
        }
        Eigen::Quaterniond r;
        r.coeffs() = q / q.norm();
        const Vec3d c = centers[v].cast<double>();
        const Vec3d lbsC = lbs.linear() * c + lbs.translation();
        positions.push_back(r * (p[v].cast<double>() - c) + lbsC);
        normals.push_back(r * n[v].cast<double>().normalized());
    }
}

void expectKernelMatches(const std::string& name, const std::vector<Vec3>& p, const std::vector<Vec3>& n,
                         const std::vector<Vec3>& centers, const SkinWeights& w, const AffineList& m) {
    std::vector<Vec3d> refP, refN;
    corReference(p, n, centers, w, m, refP, refN);
    const PackedSkin packed(p, n, w);
    std::vector<float> packedCenters;
    packed.packPositions(centers, packedCenters);
    // The hemisphere test over the pairs that share a vertex, and over every pair.
    const std::vector<std::int32_t> shared = sharedJointPairs(w);
    ThreadPool pool(3);
    for (SimdLevel level : {SimdLevel::Sse2, SimdLevel::Avx2, SimdLevel::Avx512}) {
        if (!simdLevelSupported(level)) continue;
        for (int threads : {1, 3})
            for (const bool withPairs : {true, false}) {
                SkinOptions opt;
                opt.pool = &pool;
                opt.maxThreads = threads;
                opt.simd = level;
                const std::span<const std::int32_t> pairs = withPairs ? std::span<const std::int32_t>(shared) : std::span<const std::int32_t>();
                std::vector<Vec3> pos(p.size()), nor(p.size()), posOnly(p.size());
                skinPacked(packed, BlendKind::CenterOfRotation, m, pos, nor, opt, {}, packedCenters, pairs);
                skinPacked(packed, BlendKind::CenterOfRotation, m, posOnly, {}, opt, {}, packedCenters, pairs);
                double worst = 0, worstNormal = 0;
                for (std::size_t v = 0; v < p.size(); ++v) {
                    worst = std::max({worst, (pos[v].cast<double>() - refP[v]).cwiseAbs().maxCoeff(),
                                      (posOnly[v].cast<double>() - refP[v]).cwiseAbs().maxCoeff()});
                    worstNormal = std::max(worstNormal, (nor[v].cast<double>() - refN[v]).cwiseAbs().maxCoeff());
                }
                const std::string how = std::string(simdLevelName(level)) + " " + std::to_string(threads) + " threads" +
                                        (withPairs ? ", shared pairs" : ", every pair");
                EXPECT_LE(worst, 1e-5) << name << " " << how;
                EXPECT_LE(worstNormal, 1e-5) << name << " " << how << " normals";
            }
    }
}

}  // namespace

TEST(CorCenters, MatchTheFormulaOnATubeRig) {
    TubeRigSpec spec;
    spec.rings = 10;
    spec.sides = 8;
    expectCentersMatchBruteForce(*makeTubeRig(spec), 3);
}

TEST(CorCenters, MatchTheFormulaWithTangledWeights) { expectCentersMatchBruteForce(*tangledBlob(), 6); }

TEST(CorCenters, MergedWeightsErrToSecondOrderInTheCellWidth) {
    // Entries of a cell are merged at their abA-weighted mean weights, so the first-order
    // term of each Gaussian's expansion cancels and the error is second order in the cell
    // width h = 1 / bins against sigma: measured 0.14 to 0.4 of 0.1 (h / sigma)^2 of the
    // size at 16 to 128 bins on this blob (1.6e-4 at the default 128, which the formula's
    // 1e-5 would refuse). Merging at the cells' corners instead errs to first order
    // (5e-3 of the size at 128) and fails.
    const CharacterPtr blob = tangledBlob();
    const float sigma = CorOptions{}.sigma;
    for (int bins : {32, CorOptions{}.weightBins}) {
        const double h = 1.0 / bins;
        expectCentersMatchBruteForce(*blob, 6, bins, 0.1 * (h / sigma) * (h / sigma));
    }
}

TEST(CorCenters, BlendedVerticesTurnAboutTheBoneAxis) {
    // A tube's ring shares its weights with the whole ring: its center lies on the tube's
    // axis; near a joint, where the weights change fast along the tube, at the ring's own
    // position along it.
    TubeRigSpec spec;
    spec.influences = 2;
    const CharacterPtr c = makeTubeRig(spec);
    const CorCenters cor = computeCorCenters(c->mesh, c->weights);
    int checked = 0;
    for (int v = 0; v < c->mesh.vertexCount(); ++v) {
        if (cor.fallback[v]) continue;
        EXPECT_LE(std::hypot(cor.centers[v].y(), cor.centers[v].z()), 1e-4f) << v;
        float least = 1;
        for (auto i = c->weights.offsets[v]; i < c->weights.offsets[v + 1]; ++i) least = std::min(least, c->weights.weights[i]);
        if (least > 0.3f) {
            EXPECT_NEAR(cor.centers[v].x(), c->mesh.positions[v].x(), 0.05f) << v;
        }
        ++checked;
    }
    EXPECT_GT(checked, c->mesh.vertexCount() / 2);
}

TEST(CorCenters, RigidVerticesFallBackAndAreCounted) {
    TubeRigSpec spec;
    spec.influences = 1;  // every vertex moved by one joint: none has a center
    const CharacterPtr c = makeTubeRig(spec);
    const CorCenters cor = computeCorCenters(c->mesh, c->weights);
    EXPECT_EQ(cor.fallbackCount, c->mesh.vertexCount());
    EXPECT_EQ(cor.singleJointCount, c->mesh.vertexCount());
    EXPECT_EQ(cor.centers, c->mesh.positions);
}

TEST(CorCenters, CachedOnTheCharacterWithAPackedCopy) {
    const CharacterPtr c = makeTubeRig({});
    const auto a = corData(*c), b = corData(*c);
    EXPECT_EQ(a.get(), b.get());
    EXPECT_EQ(a->packedCenters.size(), packedSkin(*c)->positions().size());
}

TEST(CorKernel, MatchesTheReferenceOnTheCourseModels) {
    SKIP_WITHOUT_COURSE_DATA();
    for (int model = 1; model <= 4; ++model) {
        const CharacterPtr c = loadCourseModel(model);
        Pose pose = Pose::rest(c->skeleton);
        for (int j = 0; j < c->skeleton.size(); ++j)
            setJointEuler(c->skeleton, pose, j, Vec3(0.3f + 0.05f * j, -0.4f + 0.03f * j, 0.7f - 0.06f * j));
        AffineList world, m;
        forwardKinematics(c->skeleton, pose, world);
        skinningTransforms(world, c->inverseBinds, m);
        std::vector<Vec3> normals;
        vertexNormals(c->mesh.positions, c->mesh.triangles, normals);
        expectKernelMatches("Model" + std::to_string(model), c->mesh.positions, normals, corData(*c)->centers.centers,
                            c->weights, m);
    }
}

TEST(CorKernel, MatchesTheReferenceOnRandomRigs) {
    // Joint counts across every fetch path, vertex counts that leave partial blocks; the
    // centers are random points (the kernel takes any).
    const int shapes[][3] = {{1, 1, 1}, {17, 4, 8}, {1001, 8, 17}, {2050, 4, 32}, {999, 13, 33}, {700, 5, 100}, {300, 4, 129}};
    for (const auto& s : shapes) {
        const RandomRig rig = makeRandomRig(s[0], s[1], s[2], 11);
        std::mt19937 rng(5);
        std::uniform_real_distribution<float> unit(-1, 1);
        std::vector<Vec3> centers(rig.positions.size());
        for (Vec3& c : centers) c = drawVec3(unit, rng);
        expectKernelMatches("random " + std::to_string(s[0]) + "x" + std::to_string(s[1]) + " J" + std::to_string(s[2]),
                            rig.positions, rig.normals, centers, rig.weights, rig.skinTransforms);
    }
}

TEST(CorKernel, MatchesTheReferenceWhetherOrNotAWeightFlips) {
    // Rotations of at most 80 degrees put every pair of joints within 160 degrees of each
    // other: no quaternion dot is negative, and the kernel takes its path without signs
    // (kernel_args.hpp, corOneHemisphere). One joint turned by a further 200 degrees has
    // negative dots with the others, so the vertices it shares flip its weight. Few joints
    // (the blocks' palettes) and 33 (the rows, read through the chunked permutes).
    for (const int joints : {6, 33}) {
        const RandomRig rig = makeRandomRig(1001, 4, joints, 3);
        std::mt19937 rng(8);
        std::uniform_real_distribution<float> unit(-1, 1);
        std::vector<Vec3> centers(rig.positions.size());
        for (Vec3& c : centers) c = drawVec3(unit, rng);
        AffineList m = randomRigidTransforms(joints, 1.4f, 4);
        expectKernelMatches("one hemisphere J" + std::to_string(joints), rig.positions, rig.normals, centers, rig.weights, m);
        m[2].linear() = (Eigen::AngleAxisf(3.5f, Vec3(0.6f, 0.0f, 0.8f)) * Quat(m[2].linear())).toRotationMatrix();
        expectKernelMatches("a joint 200 degrees on, J" + std::to_string(joints), rig.positions, rig.normals, centers, rig.weights, m);
    }
}

TEST(CorKernel, SharedJointPairsAreListedBreadthFirst) {
    // Rows {0 1}, {1 2 4}, {3} (alone), {5 6}, and a zero weight that shares nothing.
    SkinWeights w;
    w.addRow({{0, 0.5f}, {1, 0.5f}});
    w.addRow({{1, 0.4f}, {2, 0.3f}, {4, 0.3f}});
    w.addRow({{3, 1.0f}});
    w.addRow({{5, 0.5f}, {6, 0.5f}});
    w.addRow({{6, 1.0f}, {0, 0.0f}});
    // From 0: (0 1); from 1: (1 2) (1 4); from 2: (2 4); then 5's group.
    EXPECT_EQ(sharedJointPairs(w), (std::vector<std::int32_t>{0, 1, 1, 2, 1, 4, 2, 4, 5, 6}));
}

// A tube along a chain whose joint j turns by `step` radians times j about the tube's axis
// (world rotations: the quaternions of joints far apart point into opposite hemispheres).
void expectChainMatches(const std::string& name, float step, int influences) {
    TubeRigSpec spec;
    spec.joints = 12;
    spec.influences = influences;
    spec.rings = 60;
    spec.sides = 8;
    const CharacterPtr c = makeTubeRig(spec);
    Pose pose = Pose::rest(c->skeleton);
    for (int j = 1; j < c->skeleton.size(); ++j) setJointEuler(c->skeleton, pose, j, Vec3(step, 0.05f, 0.0f));
    AffineList world, m;
    forwardKinematics(c->skeleton, pose, world);
    skinningTransforms(world, c->inverseBinds, m);
    std::vector<Vec3> normals;
    vertexNormals(c->mesh.positions, c->mesh.triangles, normals);
    expectKernelMatches(name, c->mesh.positions, normals, corData(*c)->centers.centers, c->weights, m);
}

TEST(CorKernel, MatchesTheReferenceOnAChainTurnedPastHalfATurn) {
    // 0.5 radians a joint: the quaternions of joints 7 apart (3.5 radians) have a negative
    // dot whatever their signs, but they share no vertex; neighbours do, and the sign walk
    // must turn them into one hemisphere (the signless path on the pairs). With 2
    // influences the pairs make a path, so no later pair would catch a turn left out.
    expectChainMatches("a chain at 0.5 rad a joint, 2 influences", 0.5f, 2);
    expectChainMatches("a chain at 0.5 rad a joint, 3 influences", 0.5f, 3);
    // 2.1 radians a joint: joints 1 and 2 apart, which share vertices, are at 2.1 and 4.2
    // radians, no signs put all three dots >= 0 and the vertices flip weights lane by lane.
    expectChainMatches("a chain at 2.1 rad a joint", 2.1f, 3);
}

TEST(CorKernel, AFallbackVertexFollowsLbs) {
    // With each vertex's center at the vertex itself, CoR is LBS.
    const RandomRig rig = makeRandomRig(500, 4, 18, 2);
    const PackedSkin packed(rig.positions, {}, rig.weights);
    std::vector<float> centers;
    packed.packPositions(rig.positions, centers);
    std::vector<Vec3> cor(500), lbs(500);
    skinPacked(packed, BlendKind::CenterOfRotation, rig.skinTransforms, cor, {}, {}, {}, centers);
    skinPacked(packed, BlendKind::LinearBlend, rig.skinTransforms, lbs);
    for (std::size_t v = 0; v < cor.size(); ++v) ASSERT_LE((cor[v] - lbs[v]).norm(), 1e-5f) << v;
}

TEST(CorKernel, RejectsMissingCenters) {
    const RandomRig rig = makeRandomRig(20, 2, 4, 2);
    const PackedSkin packed(rig.positions, {}, rig.weights);
    std::vector<Vec3> out(20);
    EXPECT_THROW(skinPacked(packed, BlendKind::CenterOfRotation, rig.skinTransforms, out), std::invalid_argument);
}
