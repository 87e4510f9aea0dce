#include "core/weights/bone_heat.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_meshes.hpp"

using namespace marionette;
using namespace marionette::testing;

namespace {

BoneHeatOptions noLeaves() {
    BoneHeatOptions o;
    o.leafBoneFraction = 0.0f;
    return o;
}

void expectPartitionOfUnity(const SkinWeights& w, int vertexCount) {
    ASSERT_EQ(w.vertexCount(), vertexCount);
    for (int v = 0; v < vertexCount; ++v) {
        ASSERT_NEAR(w.rowSum(v), 1.0f, 1e-5f) << "vertex " << v;
        for (auto i = w.offsets[v]; i < w.offsets[v + 1]; ++i) ASSERT_GE(w.weights[i], 0.0f) << "vertex " << v;
    }
}

}  // namespace

TEST(BoneHeat, WeightsArePartitionOfUnityWithBoundedInfluences) {
    const Arm arm = makeArm();
    BoneHeatOptions o = noLeaves();
    const BoneHeatResult r = computeBoneHeatWeights(arm.skeleton, arm.mesh, o);
    expectPartitionOfUnity(r.weights, arm.mesh.vertexCount());
    EXPECT_EQ(r.weights.maxInfluences(), 2);
    EXPECT_TRUE(r.notes.empty()) << r.notes.front();
    // Keeping only the largest weight renormalizes the blended rows back to 1.
    o.maxInfluences = 1;
    const BoneHeatResult rigid = computeBoneHeatWeights(arm.skeleton, arm.mesh, o);
    expectPartitionOfUnity(rigid.weights, arm.mesh.vertexCount());
    EXPECT_EQ(rigid.weights.maxInfluences(), 1);
}

// The .attach format has no column for file joint 0: `weights` asks for it to get no weight,
// and the rows still sum to 1 over the other joints (not computed with it and then cut).
TEST(BoneHeat, AJointLeftOutGetsNoWeightAndRowsStillSumToOne) {
    const Arm arm = makeArm();
    BoneHeatOptions o = noLeaves();
    o.unweightedJoint = 0;  // the shoulder, which owns the upper arm
    const BoneHeatResult r = computeBoneHeatWeights(arm.skeleton, arm.mesh, o);
    expectPartitionOfUnity(r.weights, arm.mesh.vertexCount());
    for (int v = 0; v < arm.mesh.vertexCount(); ++v) ASSERT_EQ(r.weights.weight(v, 0), 0.0f) << "vertex " << v;
    EXPECT_EQ(r.unweightedBones, 1);
    // The upper arm's half of the tube lies nearest the shoulder's bone.
    EXPECT_NEAR(r.unweightedVertices, arm.mesh.vertexCount() / 2, arm.mesh.vertexCount() / 10);
    // Leaving out a joint that owns no bone (the wrist, a leaf here) changes nothing.
    o.unweightedJoint = 2;
    const BoneHeatResult same = computeBoneHeatWeights(arm.skeleton, arm.mesh, o);
    EXPECT_EQ(same.unweightedBones, 0);
    EXPECT_EQ(same.weights.weights, computeBoneHeatWeights(arm.skeleton, arm.mesh, noLeaves()).weights.weights);
}

TEST(BoneHeat, EachVertexFollowsTheBoneNearestIt) {
    // Bone 0-1 belongs to joint 0 (the shoulder), bone 1-2 to joint 1 (the elbow).
    const Arm arm = makeArm();
    const BoneHeatResult r = computeBoneHeatWeights(arm.skeleton, arm.mesh, noLeaves());
    int checked = 0;
    for (int v = 0; v < arm.mesh.vertexCount(); ++v) {
        const float x = arm.mesh.positions[v].x();
        if (std::abs(x - 1.0f) < 0.25f) continue;  // the blend around the elbow
        const std::uint32_t nearest = x < 1.0f ? 0 : 1;
        EXPECT_GT(r.weights.weight(v, nearest), 0.5f) << "vertex at x = " << x;
        ++checked;
    }
    EXPECT_GT(checked, 400);
}

TEST(BoneHeat, WeightsChangeSmoothlyAcrossTheJoint) {
    const Arm arm = makeArm(80, 16);
    const BoneHeatResult r = computeBoneHeatWeights(arm.skeleton, arm.mesh, noLeaves());
    // The elbow's weight rises monotonically along the arm, with no jump between rings, and
    // it blends (neither 0 nor 1) over a band around the elbow rather than switching.
    float previous = -1.0f, largestStep = 0.0f;
    int blended = 0;
    for (int v = 1; v < arm.mesh.vertexCount() - 1; v += 16) {  // one vertex per ring
        const float w = r.weights.weight(v, 1);
        if (previous >= 0.0f) {
            EXPECT_GE(w, previous - 1e-4f) << "at x = " << arm.mesh.positions[v].x();
            largestStep = std::max(largestStep, w - previous);
        }
        blended += w > 0.1f && w < 0.9f;
        previous = w;
    }
    EXPECT_LT(largestStep, 0.15f);
    EXPECT_GE(blended, 3);
    // Around each ring the weight is the same (the arm is symmetric about its axis).
    for (int ring = 0; ring < 80; ++ring)
        for (int k = 1; k < 16; ++k)
            ASSERT_NEAR(r.weights.weight(1 + ring * 16 + k, 1), r.weights.weight(1 + ring * 16, 1), 1e-3f);
}

TEST(BoneHeat, LeafJointsOwnWhatLiesBeyondThemWhenAsked) {
    // The wrist (a leaf at x = 2) with a bone of its own: the hand beyond x = 2 is its.
    Arm arm;
    appendTube(arm.mesh, 0.0f, 2.6f, 0.2f, 52, 12);
    arm.skeleton = skeletonAt({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {-1, 0, 1});
    BoneHeatOptions o;
    o.leafBoneFraction = 0.5f;
    const BoneHeatResult r = computeBoneHeatWeights(arm.skeleton, arm.mesh, o);
    const BoneHeatResult none = computeBoneHeatWeights(arm.skeleton, arm.mesh, noLeaves());
    for (int v = 0; v < arm.mesh.vertexCount(); ++v) {
        if (arm.mesh.positions[v].x() < 2.3f) continue;
        EXPECT_GT(r.weights.weight(v, 2), 0.5f);
        EXPECT_EQ(none.weights.weight(v, 2), 0.0f);
    }
}

TEST(BoneHeat, ANearerBoneHiddenBehindTheSurfaceGivesNoHeat) {
    // Two separate tubes side by side. Tube A (x in [0, 2], centered at y = 0) holds bone A
    // near its far side (y = -0.25); tube B (centered at y = 0.6) holds bone B on its axis.
    // A's vertices at y = +0.3 are nearer bone B (0.3) than bone A (0.55), but B is hidden
    // behind tube B's surface: they must follow A.
    Mesh mesh;
    appendTube(mesh, 0.0f, 2.0f, 0.3f, 30, 24, 0.0f);
    const int tubeA = mesh.vertexCount();
    appendTube(mesh, 0.0f, 2.0f, 0.25f, 30, 24, 0.6f);
    // Joint 0 (root, far away) has two children; each bone's owner is its upper end.
    const Skeleton s = skeletonAt({{-5, 0, 0}, {0, -0.25f, 0}, {2, -0.25f, 0}, {0, 0.6f, 0}, {2, 0.6f, 0}},
                                  {-1, 0, 1, 0, 3});
    const BoneHeatResult r = computeBoneHeatWeights(s, mesh, noLeaves());
    expectPartitionOfUnity(r.weights, mesh.vertexCount());
    int facingB = 0;
    for (int v = 0; v < tubeA; ++v) {
        const Vec3& p = mesh.positions[v];
        if (p.y() < 0.25f || p.x() < 0.5f || p.x() > 1.5f) continue;
        ++facingB;
        EXPECT_GT(r.weights.weight(v, 1), 0.9f) << "vertex at " << p.transpose();
        EXPECT_LT(r.weights.weight(v, 3), 0.01f) << "vertex at " << p.transpose();
    }
    EXPECT_GT(facingB, 10);
}
