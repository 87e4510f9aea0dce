// An instance: a shared character, its own pose and placement; forward kinematics once per
// change; root motion and placement kept apart.
#include "core/scene/instance.hpp"

#include <gtest/gtest.h>

#include "core/builtin/builtin_characters.hpp"
#include "core/scene/scene_bounds.hpp"
#include "test_support.hpp"

using namespace marionette;

TEST(Instance, ForwardKinematicsRunsOncePerPoseChange) {
    SKIP_WITHOUT_COURSE_DATA();
    Instance instance(loadCourseModel(1));
    instance.jointWorld();
    instance.skinTransforms();
    instance.positions();
    instance.vertexNormals();
    instance.positions(method("dqs"));
    EXPECT_EQ(instance.forwardKinematicsRuns(), 1);
    instance.setJointTransform(3, 0.2f, 0, 0);
    instance.setJointTransform(4, 0.2f, 0, 0);
    EXPECT_EQ(instance.forwardKinematicsRuns(), 1);  // nothing asked yet: nothing run
    instance.positions();
    instance.jointWorld();
    EXPECT_EQ(instance.forwardKinematicsRuns(), 2);
}

TEST(Instance, TranslationOnTheRootMovesTheWholeMesh) {
    SKIP_WITHOUT_COURSE_DATA();
    for (const CharacterPtr& c : {loadCourseModel(1), makeBuiltinCharacter("humanoid")}) {
        Instance instance(c);
        Pose pose = Pose::rest(c->skeleton);
        const int root = c->skeleton.root();
        const Vec3 move(0.25f, -1.5f, 2.0f);
        pose[root].translation += move;
        instance.setPose(pose);
        const auto& out = instance.positions();
        for (int v = 0; v < c->mesh.vertexCount(); ++v)
            ASSERT_TRUE(out[v].isApprox(c->mesh.positions[v] + move, 1e-5f)) << c->name << " vertex " << v;
        for (int j = 0; j < c->skeleton.size(); ++j)
            EXPECT_TRUE(instance.jointWorld()[j].translation().isApprox(c->skeleton.restWorld(j).translation() + move, 1e-5f));
    }
}

TEST(Instance, PlacementIsApartFromThePose) {
    Instance instance(makeBuiltinCharacter("dog"));
    const Bounds before = restBounds(instance);
    instance.placement.position = Vec3(3, 0, 0);
    instance.placement.rotationDegrees = Vec3(0, 90, 0);
    // The pose and its skinning do not see the placement...
    EXPECT_TRUE(isRestPose(instance.character().skeleton, instance.pose()));
    EXPECT_TRUE(instance.positions()[0].isApprox(instance.character().mesh.positions[0], 1e-5f));
    // ...the world does: turned 90 degrees about y, then moved 3 along x.
    const Vec3 p = instance.character().mesh.positions[0];
    EXPECT_TRUE((instance.worldMatrix() * p).isApprox(Vec3(p.z() + 3, p.y(), -p.x()), 1e-5f));
    const Bounds after = restBounds(instance);
    EXPECT_NEAR(after.center().x(), before.center().z() + 3, 1e-4f);
}

TEST(Instance, SetJointTransformTurnsOnTopOfTheRestRotation) {
    std::vector<Joint> joints(2);
    joints[1].parent = 0;
    joints[1].rest.translation = Vec3(0, 1, 0);
    joints[1].rest.rotation = Quat(Eigen::AngleAxisf(0.5f, Vec3::UnitZ()));
    auto c = std::make_shared<Character>();
    c->skeleton = Skeleton::fromJoints(joints);
    c->inverseBinds = inverseBindsFromRest(c->skeleton);
    Instance instance(c);
    instance.setJointTransform(1, 0, 0, 0);
    EXPECT_TRUE(instance.pose()[1].rotation.isApprox(joints[1].rest.rotation));
    instance.setJointTransform(1, 0, 0, 0.25f);
    EXPECT_TRUE(instance.pose()[1].rotation.isApprox(Quat(Eigen::AngleAxisf(0.75f, Vec3::UnitZ())), 1e-6f));
}

TEST(Instance, EachMethodsResultIsKeptApart) {
    SKIP_WITHOUT_COURSE_DATA();
    Instance instance(loadCourseModel(2));
    instance.setJointTransform(6, 0, 1.4f, 0);  // a twist: LBS and DQS differ
    const std::vector<Vec3> lbs = instance.positions(method("lbs"));
    const std::vector<Vec3> dqs = instance.positions(method("dqs"));
    EXPECT_NE(lbs, dqs);
    EXPECT_EQ(instance.positions(), lbs);  // the instance's own method is the default, LBS
    instance.method = &method("dqs");
    EXPECT_EQ(instance.positions(), dqs);
}

TEST(Instance, InstancesShareTheCharactersPackedSkin) {
    const CharacterPtr c = makeBuiltinCharacter("lamp");
    Instance a(c), b(c);
    a.setJointTransform(1, 0.3f, 0, 0);
    b.setJointTransform(1, -0.3f, 0, 0);
    EXPECT_NE(a.positions(), b.positions());
    EXPECT_EQ(a.characterPtr().get(), b.characterPtr().get());
}

TEST(SceneBounds, VisibleInstancesOnly) {
    Scene scene;
    scene.instances.emplace_back(makeBuiltinCharacter("humanoid"));
    scene.instances.emplace_back(makeBuiltinCharacter("humanoid"));
    scene.instances[1].placement.position = Vec3(10, 0, 0);
    EXPECT_GT(sceneRestBounds(scene).max.x(), 9.0f);
    scene.instances[1].visible = false;
    EXPECT_LT(sceneRestBounds(scene).max.x(), 2.0f);
}
