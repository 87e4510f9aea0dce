// Delta mush: the rest mesh at rest, the same deformation under any rigid motion, seams that
// do not open, rest offsets carried in the frames, and a smoother result than LBS.
#include <gtest/gtest.h>

#include "core/metrics/deformation_metrics.hpp"
#include "core/pose/forward_kinematics.hpp"
#include "core/skinning/delta_mush.hpp"
#include "core/skinning/tube_rig.hpp"
#include "test_support.hpp"

using namespace marionette;

namespace {

CharacterPtr arm() {
    TubeRigSpec spec;
    spec.rings = 40;
    spec.sides = 16;
    return makeTubeRig(spec);
}

AffineList transformsFor(const Character& c, const Pose& pose) {
    AffineList world, m;
    forwardKinematics(c.skeleton, pose, world);
    skinningTransforms(world, c.inverseBinds, m);
    return m;
}

Pose bent(const Character& c, float angle) {
    Pose pose = Pose::rest(c.skeleton);
    pose[1].rotation = Quat(Eigen::AngleAxisf(angle, Vec3::UnitZ()));
    return pose;
}

}  // namespace

TEST(DeltaMush, RigidMotionOfTheWholeRigMovesTheResultRigidly) {
    const CharacterPtr c = arm();
    const Pose pose = bent(*c, 1.2f);
    Pose moved = pose;
    moved[0].rotation = Quat(Eigen::AngleAxisf(0.8f, Vec3(1, 1, 0).normalized()));
    moved[0].translation = Vec3(0.3f, -2, 1);
    std::vector<Vec3> a, b;
    skinCharacter(method("mush"), *c, transformsFor(*c, pose), a);
    skinCharacter(method("mush"), *c, transformsFor(*c, moved), b);
    const Affine motion = Eigen::Translation3f(moved[0].translation) * moved[0].rotation;
    for (std::size_t v = 0; v < a.size(); ++v) ASSERT_LE((motion * a[v] - b[v]).norm(), 1e-5f) << v;
}

TEST(DeltaMush, ASeamDoesNotOpen) {
    // Duplicate every vertex of one ring into a seam: each copy used by the triangles on
    // one side of the ring. Posed, the two copies stay together.
    const CharacterPtr original = arm();
    auto c = std::make_shared<Character>(*original);
    const int sides = 16, ring = 20;
    std::vector<std::uint32_t> copyOf(c->mesh.positions.size(), 0);
    for (int k = 0; k < sides; ++k) {
        const std::uint32_t v = ring * sides + k;
        copyOf[v] = static_cast<std::uint32_t>(c->mesh.positions.size());
        c->mesh.positions.push_back(c->mesh.positions[v]);
        std::vector<std::pair<std::uint32_t, float>> row;
        for (auto i = c->weights.offsets[v]; i < c->weights.offsets[v + 1]; ++i)
            row.emplace_back(c->weights.joints[i], c->weights.weights[i]);
        c->weights.addRow(row);
    }
    for (Triangle& t : c->mesh.triangles) {
        bool ahead = false;  // a triangle reaching past the ring uses the copies
        for (std::uint32_t v : t) ahead = ahead || (v < std::uint32_t(40 * sides) && int(v) / sides > ring);
        if (!ahead) continue;
        for (std::uint32_t& v : t)
            if (int(v) / sides == ring && v < std::uint32_t(40 * sides)) v = copyOf[v];
    }
    std::vector<Vec3> posed;
    skinCharacter(method("mush"), *c, transformsFor(*c, bent(*c, 1.0f)), posed);
    for (int k = 0; k < sides; ++k) {
        const std::uint32_t v = ring * sides + k;
        EXPECT_LE((posed[v] - posed[copyOf[v]]).norm(), 1e-6f) << k;
    }
}

TEST(DeltaMush, RestOffsetsRideInTheFrames) {
    // At rest an offset comes out as is; a rigid motion of the rig turns it with the rig.
    const CharacterPtr c = arm();
    std::vector<Vec3> rest = c->mesh.positions;
    rest[100] += Vec3(0.0f, 0.05f, 0.0f);
    const Pose restPose = Pose::rest(c->skeleton);
    std::vector<Vec3> out(rest.size());
    method("mush").skin({*c, transformsFor(*c, restPose), rest}, {out, {}}, {});
    EXPECT_LE((out[100] - rest[100]).norm(), 1e-6f);
    Pose turned = restPose;
    turned[0].rotation = Quat(Eigen::AngleAxisf(1.0f, Vec3::UnitX()));
    std::vector<Vec3> plain(rest.size());
    method("mush").skin({*c, transformsFor(*c, turned), rest}, {out, {}}, {});
    method("mush").skin({*c, transformsFor(*c, turned), {}}, {plain, {}}, {});
    EXPECT_LE((out[100] - plain[100] - turned[0].rotation * Vec3(0.0f, 0.05f, 0.0f)).norm(), 1e-5f);
}

TEST(DeltaMush, SmootherThanLbsAtABend) {
    // A sharp bend: LBS pinches the inside of the elbow; delta mush spreads it.
    const CharacterPtr c = arm();
    const AffineList m = transformsFor(*c, bent(*c, 1.8f));
    std::vector<Vec3> lbs, mush;
    skinCharacter(method("lbs"), *c, m, lbs);
    skinCharacter(method("mush"), *c, m, mush);
    const auto basis = metricsBasis(*c);
    EXPECT_LT(basis->measure(mush).strain.max, basis->measure(lbs).strain.max);
}

TEST(DeltaMush, TheIterationCountIsAParameter) {
    const CharacterPtr c = arm();
    DeltaMushOptions none;
    none.iterations = 0;  // no smoothing: no deltas, plain LBS
    const DeltaMush mush(c->mesh, none);
    const AffineList m = transformsFor(*c, bent(*c, 1.0f));
    std::vector<Vec3> lbs, out(c->mesh.positions.size());
    skinCharacter(method("lbs"), *c, m, lbs);
    mush.apply(lbs, out, {}, {}, {});
    for (std::size_t v = 0; v < out.size(); ++v) ASSERT_LE((out[v] - lbs[v]).norm(), 1e-6f) << v;
    EXPECT_THROW(DeltaMush(c->mesh, DeltaMushOptions{-1, 0.5f}), std::invalid_argument);
    EXPECT_THROW(DeltaMush(c->mesh, DeltaMushOptions{10, 0.0f}), std::invalid_argument);
}

TEST(DeltaMush, AMeshWithoutTrianglesIsLbs) {
    auto c = std::make_shared<Character>(*arm());
    c->mesh.triangles.clear();
    const AffineList m = transformsFor(*c, bent(*c, 1.0f));
    std::vector<Vec3> lbs, mush;
    skinCharacter(method("lbs"), *c, m, lbs);
    skinCharacter(method("mush"), *c, m, mush);
    for (std::size_t v = 0; v < lbs.size(); ++v) ASSERT_LE((lbs[v] - mush[v]).norm(), 1e-6f) << v;
}
