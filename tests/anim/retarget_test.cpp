// Retargeting: a clip on its own skeleton comes out the same; world-space deltas from each
// rest pose (a T-pose clip keeps an A-pose character's arms where they belong); root motion
// scaled by the hip heights; joints matched by name or through a map file.
#include <gtest/gtest.h>

#include <random>

#include "anim_test_support.hpp"
#include "core/anim/clip_evaluation.hpp"
#include "core/anim/retarget.hpp"
#include "core/pose/forward_kinematics.hpp"
#include "test_support.hpp"
#include "random_draws.hpp"

using namespace marionette;
using namespace marionette::test;

namespace {

// Every joint keyed at its own uneven times, with root motion.
Clip busyClip(const Skeleton& s, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-0.6f, 0.6f), gap(0.05f, 0.4f);
    Clip clip;
    clip.name = "busy";
    const Interpolation kinds[] = {Interpolation::Step, Interpolation::Linear, Interpolation::Spline};
    for (int j = 0; j < s.size(); ++j) {
        JointTrack t;
        t.joint = j;
        float time = 0;
        for (int k = 0; k < 6; ++k, time += gap(rng)) {
            const Interpolation how = kinds[rng() % 3];
            t.rotation.times.push_back(time);
            t.rotation.values.push_back(s.joint(j).rest.rotation * quatFromEulerXYZ(drawVec3(u, rng)));
            t.rotation.interpolation.push_back(how);
            if (j == s.root()) {
                t.translation.times.push_back(time);
                t.translation.values.push_back(s.joint(j).rest.translation + drawVec3(u, rng));
                t.translation.interpolation.push_back(how);
            }
        }
        clip.duration = std::max(clip.duration, time);
        clip.tracks.push_back(std::move(t));
    }
    return clip;
}

std::vector<Affine, Eigen::aligned_allocator<Affine>> worldAt(const Clip& c, const Skeleton& s, float t) {
    AffineList w;
    forwardKinematics(s, evaluateClip(c, s, t), w);
    return w;
}

// A shoulder and an arm: the arm along +x (T-pose) or turned 45 degrees down about z (A-pose),
// the hips `hip` above the feet.
Skeleton armRig(bool aPose, float hip) {
    std::vector<Joint> j(4);
    j[0].name = "Hips";
    j[0].rest.translation = Vec3(0, hip, 0);
    j[1].name = "Foot";
    j[1].parent = 0;
    j[1].rest.translation = Vec3(0, -hip, 0);
    j[2].name = aPose ? "mixamorig:Left_Arm" : "LeftArm";
    j[2].parent = 0;
    j[2].rest.translation = Vec3(0.2f, 0.5f * hip, 0);
    if (aPose) j[2].rest.rotation = Quat(Eigen::AngleAxisf(-0.785398f, Vec3::UnitZ()));
    j[3].name = "LeftHand";
    j[3].parent = 2;
    j[3].rest.translation = Vec3(0.6f * hip, 0, 0);
    return Skeleton::fromJoints(j);
}

}  // namespace

TEST(Retarget, OntoItsOwnSkeletonIsTheIdentity) {
    SKIP_WITHOUT_COURSE_DATA();
    const Skeleton& s = loadCourseModel(1)->skeleton;
    const Clip clip = busyClip(s, 4);
    RetargetReport report;
    const Clip same = retargetClip(clip, s, s, mapJointsByName(s, s), &report);
    EXPECT_EQ(report.drivenJoints, s.size());
    EXPECT_FLOAT_EQ(report.heightRatio, 1.0f);
    EXPECT_EQ(report.resampledChannels, 0);
    for (float t = -0.1f; t < clip.duration + 0.2f; t += 0.013f)
        EXPECT_TRUE(evaluateClip(same, s, t).nearlyEquals(evaluateClip(clip, s, t), 2e-6f)) << t;
}

TEST(Retarget, CarriesWorldDeltasFromEachRestPose) {
    const Skeleton t = armRig(false, 1.0f), a = armRig(true, 1.0f);
    // The T-pose clip: at rest at 0, the arm raised 30 degrees (about z, in the world) at 1.
    Clip clip;
    clip.duration = 1;
    JointTrack arm;
    arm.joint = 2;
    arm.rotation = keyframes<Quat>({0, 1}, {Quat::Identity(), Quat(Eigen::AngleAxisf(0.5236f, Vec3::UnitZ()))}, Interpolation::Linear);
    clip.tracks.push_back(arm);
    const JointMap map = mapJointsByName(t, a);
    ASSERT_EQ(map.sourceOf, (std::vector<int>{0, 1, 2, 3}));  // "mixamorig:Left_Arm" is "LeftArm"
    const Clip onA = retargetClip(clip, t, a, map);
    // At time 0 the A-pose character keeps its own rest: its arms stay down, not flung out to a T.
    EXPECT_TRUE(evaluateClip(onA, a, 0).nearlyEquals(Pose::rest(a), 1e-6f));
    // At time 1 its arm has turned by the same 30 degrees from its rest, in the world.
    const auto world = worldAt(onA, a, 1);
    const Vec3 restDir = (a.restWorld(3).translation() - a.restWorld(2).translation()).normalized();
    const Vec3 dir = (world[3].translation() - world[2].translation()).normalized();
    EXPECT_LT((dir - Eigen::AngleAxisf(0.5236f, Vec3::UnitZ()) * restDir).norm(), 1e-5f) << dir.transpose();
}

TEST(Retarget, ScalesRootMotionByTheHipHeights) {
    const Skeleton tall = armRig(false, 2.0f), small = armRig(false, 1.0f);
    EXPECT_FLOAT_EQ(hipHeight(tall, 0), 2.0f);
    Clip clip;
    clip.duration = 1;
    JointTrack hips;
    hips.joint = 0;
    hips.translation = keyframes<Vec3>({0, 1}, {Vec3(0, 2, 0), Vec3(3, 2.5f, 0)}, Interpolation::Spline);
    clip.tracks.push_back(hips);
    RetargetReport report;
    const Clip out = retargetClip(clip, tall, small, mapJointsByName(tall, small), &report);
    EXPECT_FLOAT_EQ(report.heightRatio, 0.5f);
    EXPECT_LT((evaluateClip(out, small, 1)[0].translation - Vec3(1.5f, 1.25f, 0)).norm(), 1e-6f);
    EXPECT_LT((evaluateClip(out, small, 0)[0].translation - Vec3(0, 1, 0)).norm(), 1e-6f);
}

TEST(Retarget, SkippedSourceJointsAreFoldedIn) {
    // The target's joint 1 is driven by source joint 2; source joint 1 between them turns too.
    const Skeleton src = chainSkeleton(3), dst = chainSkeleton(2);
    Clip clip;
    clip.duration = 1;
    for (int j : {1, 2}) {
        JointTrack t;
        t.joint = j;
        t.rotation = keyframes<Quat>({0, 0.5f * j}, {Quat::Identity(), quatFromEulerXYZ(Vec3(0.3f * j, 0, 0.2f))}, Interpolation::Linear);
        clip.tracks.push_back(t);
    }
    JointMap map;
    map.sourceOf = {0, 2};
    RetargetReport report;
    const Clip out = retargetClip(clip, src, dst, map, &report);
    EXPECT_EQ(report.resampledChannels, 1);
    for (float t : {0.0f, 0.5f, 1.0f}) {  // the key times of both source channels
        const auto ws = worldAt(clip, src, t);
        const auto wd = worldAt(out, dst, t);
        const Quat ds(ws[2].rotation()), dd(wd[1].rotation());
        EXPECT_LT(angleBetween(ds, dd), 1e-5f) << t;  // both rests are the identity: same world rotation
    }
}

TEST(Retarget, JointMapFiles) {
    const Skeleton t = armRig(false, 1), a = armRig(true, 1);
    const JointMap m = parseJointMap("# source target\nLeftHand mixamorig:Left_Arm\n2 3\n- Foot\n", "m.map", t, a);
    EXPECT_EQ(m.sourceOf, (std::vector<int>{0, -1, 3, 2}));  // Hips by name; Foot driven by nothing
    const auto parse = [&](const char* text) { return [&, text] { parseJointMap(text, "bad.map", t, a); }; };
    expectInputError(parse("Hips\n"), 1, "expected 'SOURCE_JOINT TARGET_JOINT'");
    expectInputError(parse("Hips Nope\n"), 1, "the target has no joint 'Nope'");
    expectInputError(parse("Nope Hips\n"), 1, "the source has no joint 'Nope'");
    expectInputError(parse("Hips Hips\n\nFoot 0\n"), 3, "target joint '0' is mapped twice");
    expectInputError(parse("9 Hips\n"), 1, "the source has no joint '9'");
    EXPECT_EQ(normalizedJointName("mixamorig:Left_Arm"), "leftarm");
    EXPECT_EQ(normalizedJointName("Armature|Spine.001"), "spine001");
}

TEST(Retarget, RefusesAMapThatDrivesNothing) {
    const Skeleton s = chainSkeleton(2);
    JointMap none;
    none.sourceOf = {-1, -1};
    EXPECT_THROW(retargetClip(Clip{}, s, s, none), std::invalid_argument);
}
