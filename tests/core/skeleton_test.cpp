#include "core/rig/skeleton.hpp"

#include <gtest/gtest.h>

#include "core/io/course/skel_reader.hpp"
#include "core/pose/forward_kinematics.hpp"
#include "core/rig/character.hpp"
#include "test_support.hpp"

using namespace marionette;

namespace {
// root at (1,0,0); a at +(0,1,0); b at +(0,0,2) under a; c at +(3,0,0) under root.
Skeleton smallTree() { return parseSkel("1 0 0 -1\n0 1 0 0\n0 0 2 1\n3 0 0 0\n", "tree.skel"); }
}  // namespace

TEST(Skeleton, ChildrenAndRoot) {
    const Skeleton s = smallTree();
    EXPECT_EQ(s.root(), 0);
    EXPECT_EQ(s.children(0), (std::vector<int>{1, 3}));
    EXPECT_EQ(s.children(1), (std::vector<int>{2}));
    EXPECT_TRUE(s.children(2).empty());
    EXPECT_EQ(s.topologicalOrder(), (std::vector<int>{0, 1, 2, 3}));
}

TEST(Skeleton, RestWorldIsTheSumOfTranslations) {
    const Skeleton s = smallTree();
    EXPECT_TRUE(s.restWorld(2).translation().isApprox(Vec3(1, 1, 2)));
    EXPECT_TRUE(s.restWorld(3).translation().isApprox(Vec3(4, 0, 0)));
    const AffineList inverseBinds = inverseBindsFromRest(s);
    for (int j = 0; j < s.size(); ++j) EXPECT_TRUE((inverseBinds[j] * s.restWorld(j)).matrix().isIdentity(1e-6f));
}

TEST(Skeleton, ForwardKinematicsMatchesHandComputedValues) {
    const Skeleton s = smallTree();
    Pose pose = Pose::rest(s);
    // Rotate the root 90 degrees about z: x -> y, y -> -x.
    setJointEuler(s, pose, 0, Vec3(0, 0, 1.5707963f));
    // And joint a 90 degrees about x: its child's offset (0,0,2) -> (0,-2,0) in a's parent frame.
    setJointEuler(s, pose, 1, Vec3(1.5707963f, 0, 0));
    AffineList world;
    forwardKinematics(s, pose, world);
    EXPECT_TRUE(world[0].translation().isApprox(Vec3(1, 0, 0), 1e-6f));
    EXPECT_LT(world[1].translation().norm(), 1e-5f);  // (1,0,0) + Rz*(0,1,0) = (0,0,0)
    // b: root + Rz*( (0,1,0) + Rx*(0,0,2) ) = (1,0,0) + Rz*(0,-1,0) = (1,0,0) + (1,0,0) = (2,0,0)
    EXPECT_TRUE(world[2].translation().isApprox(Vec3(2, 0, 0), 1e-5f)) << world[2].translation().transpose();
    EXPECT_TRUE(world[3].translation().isApprox(Vec3(1, 3, 0), 1e-5f));  // (1,0,0) + Rz*(3,0,0)
}

TEST(Skeleton, BindPoseFKTimesInverseBindIsIdentity) {
    SKIP_WITHOUT_COURSE_DATA();
    for (const Skeleton& sk : {smallTree(), readSkel(courseModel(1) + ".skel")}) {
        AffineList world;
        forwardKinematics(sk, Pose::rest(sk), world);
        const AffineList inverseBinds = inverseBindsFromRest(sk);
        for (int j = 0; j < sk.size(); ++j) EXPECT_TRUE((inverseBinds[j] * world[j]).matrix().isIdentity(1e-5f));
    }
}

TEST(Skeleton, ParentAfterChildIsFine) {
    // Joint 0's parent is joint 2, which comes later; joint 1 is the root.
    const Skeleton s = parseSkel("0 1 0 2\n5 0 0 -1\n0 0 1 1\n", "late.skel");
    EXPECT_EQ(s.root(), 1);
    EXPECT_EQ(s.topologicalOrder(), (std::vector<int>{1, 2, 0}));
    EXPECT_TRUE(s.restWorld(0).translation().isApprox(Vec3(5, 1, 1)));
}

TEST(Skeleton, DeepChainHasNoRecursion) {
    std::string text = "0 0 0 -1\n";
    const int n = 200000;
    for (int i = 1; i < n; ++i) text += "0 0.001 0 " + std::to_string(i - 1) + "\n";
    const Skeleton s = parseSkel(text, "chain.skel");
    EXPECT_EQ(s.size(), n);
    EXPECT_NEAR(s.restWorld(n - 1).translation().y(), 0.001f * (n - 1), 1.0f);
    AffineList world;
    forwardKinematics(s, Pose::rest(s), world);
    EXPECT_EQ(static_cast<int>(world.size()), n);
}

TEST(Skeleton, SubtreeForwardKinematicsMatchesTheWholeWalk) {
    const Skeleton s = smallTree();
    Pose pose = Pose::rest(s);
    AffineList world;
    forwardKinematics(s, pose, world);
    setJointEuler(s, pose, 1, Vec3(0.4f, -0.3f, 0.2f));
    pose[2].translation = Vec3(0, 0.5f, 2);
    AffineList whole, partial = world;
    forwardKinematics(s, pose, whole);
    forwardKinematics(s, pose, partial, 1);  // only a and its child b change
    for (int j = 0; j < s.size(); ++j) EXPECT_TRUE(partial[j].matrix().isApprox(whole[j].matrix(), 1e-6f)) << j;
    EXPECT_TRUE(partial[3].matrix().isApprox(world[3].matrix()));  // c is not under a
}

TEST(Skeleton, TranslationAndScaleChannelsComposeAsTRS) {
    const Skeleton s = smallTree();
    Pose pose = Pose::rest(s);
    pose[1].scale = Vec3(2, 2, 2);          // a's frame doubles: b's offset (0,0,2) reaches (0,0,4)
    pose[3].translation = Vec3(0, 0, -1);   // c moved to (1,0,-1)
    AffineList world;
    forwardKinematics(s, pose, world);
    EXPECT_TRUE(world[2].translation().isApprox(Vec3(1, 1, 4), 1e-6f));
    EXPECT_TRUE(world[3].translation().isApprox(Vec3(1, 0, -1), 1e-6f));
}
