// What makes DQS DQS: rigid transforms round-trip, antipodal quaternions are aligned before
// blending, a twist keeps its radius where LBS collapses (the candy wrapper), scale is dropped.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/skinning/dual_quaternion.hpp"
#include "core/skinning/fast_skinning.hpp"
#include "test_support.hpp"
#include "random_draws.hpp"

using namespace marionette;

namespace {

constexpr float kPi = 3.14159265f;

Affine rotationAboutZ(float angle) {
    Affine a = Affine::Identity();
    a.rotate(Eigen::AngleAxisf(angle, Vec3::UnitZ()));
    return a;
}

// One vertex at p, weighted half and half between two joints.
Vec3 skinHalfAndHalf(BlendKind method, const Affine& a, const Affine& b, const Vec3& p) {
    SkinWeights w;
    w.addRow({{0, 0.5f}, {1, 0.5f}});
    std::vector<Vec3> out;
    skinVectors(PackedSkin({p}, {}, w), method, AffineList{a, b}, out);
    return out[0];
}

}  // namespace

TEST(DualQuaternion, RigidTransformRoundTrips) {
    Affine m = Affine::Identity();
    m.translate(Vec3(0.3f, -1.2f, 2.0f));
    m.rotate(Eigen::AngleAxisf(2.5f, Vec3(1, 2, -0.5f).normalized()));
    const DualQuat dq = dualQuatFromTransform(m);
    EXPECT_NEAR(dq.real.norm(), 1.0f, 1e-6f);
    EXPECT_NEAR(dq.real.coeffs().dot(dq.dual.coeffs()), 0.0f, 1e-6f);  // a unit dual quaternion
    EXPECT_TRUE(transformFromDualQuat(dq).matrix().isApprox(m.matrix(), 1e-5f));
}

TEST(DualQuaternion, AntipodalQuaternionsAreAlignedBeforeBlending) {
    // q and -q are the same rotation, and the matrix-to-quaternion conversion picks its
    // sign by which branch it takes, so two rotations close together can come out in
    // opposite hemispheres. Find such a pair (40 degrees apart or less), blend it half and
    // half: the result must be the rotation halfway between them (the slerp midpoint).
    // Without the sign fix the blend would be about (qa - qb), a different rotation.
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    Affine a, b;
    DualQuat qa, qb;
    bool found = false;
    for (int i = 0; i < 100000 && !found; ++i) {
        const Vec3 axis = drawVec3(unit, rng).normalized();
        a = Affine(Eigen::AngleAxisf(kPi * unit(rng), axis));
        const float angle = 0.7f * unit(rng);
        b = a * Eigen::AngleAxisf(angle, drawVec3(unit, rng).normalized());
        qa = dualQuatFromTransform(a);
        qb = dualQuatFromTransform(b);
        found = qa.real.coeffs().dot(qb.real.coeffs()) < -0.5f;
    }
    ASSERT_TRUE(found) << "the test needs antipodal quaternions";
    const Quat halfway = qa.real.slerp(0.5f, qb.real);  // Eigen's slerp takes the short way
    const Vec3 p(0.3f, -0.8f, 0.5f);
    for (SimdLevel level : {SimdLevel::Sse2, SimdLevel::Avx2, SimdLevel::Avx512}) {
        if (!simdLevelSupported(level)) continue;
        SkinWeights w;
        w.addRow({{0, 0.5f}, {1, 0.5f}});
        std::vector<Vec3> out;
        SkinOptions opt;
        opt.simd = level;
        skinVectors(PackedSkin({p}, {}, w), BlendKind::DualQuaternion, AffineList{a, b}, out, nullptr, opt);
        EXPECT_TRUE(out[0].isApprox(halfway * p, 1e-5f))
            << simdLevelName(level) << ": " << out[0].transpose() << " vs " << (halfway * p).transpose();
    }
}

TEST(DualQuaternion, TwistKeepsItsRadiusWhereLinearBlendCollapses) {
    // The candy wrapper: half on the identity, half on a 180-degree twist about the bone (z).
    const Vec3 p(1, 0, 0.5f);
    const Vec3 lbs = skinHalfAndHalf(BlendKind::LinearBlend, Affine::Identity(), rotationAboutZ(kPi), p);
    const Vec3 dqs = skinHalfAndHalf(BlendKind::DualQuaternion, Affine::Identity(), rotationAboutZ(kPi), p);
    EXPECT_LT(lbs.head<2>().norm(), 1e-5f);             // LBS: the wrapper pinches to the axis
    EXPECT_NEAR(dqs.head<2>().norm(), 1.0f, 1e-5f);     // DQS: a 90-degree turn, radius kept
    EXPECT_NEAR(dqs.z(), 0.5f, 1e-6f);
}

TEST(DualQuaternion, ScaleIsDroppedRigidPartKept) {
    Affine scaled = Affine::Identity();
    scaled.translate(Vec3(0, 1, 0));
    scaled.rotate(Eigen::AngleAxisf(0.5f, Vec3::UnitX()));
    Affine rigid = scaled;
    scaled.scale(2.0f);
    const Vec3 p(0.3f, 0.4f, -0.2f);
    const Vec3 got = skinHalfAndHalf(BlendKind::DualQuaternion, scaled, scaled, p);
    EXPECT_TRUE(got.isApprox(rigid * p, 1e-5f)) << got.transpose();
}
