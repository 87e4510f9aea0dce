// The sampling job: the same values as the direct evaluation to the last bit, whichever way
// time moves; rest values for what the clip leaves out; clips that do not fit are refused.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "anim_test_support.hpp"
#include "core/anim/clip_check.hpp"
#include "core/anim/clip_evaluation.hpp"
#include "core/anim/sampling_job.hpp"
#include "random_draws.hpp"

using namespace marionette;
using namespace marionette::test;

namespace {

// Joints 0..n-1 keyed at their own, uneven times, every interpolation mixed in.
ClipPtr mixedClip(int joints, int keys, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-1, 1), gap(0.01f, 0.5f);
    auto clip = std::make_shared<Clip>();
    clip->name = "mixed";
    const Interpolation kinds[] = {Interpolation::Step, Interpolation::Linear, Interpolation::Spline};
    for (int j = 0; j < joints; ++j) {
        JointTrack track;
        track.joint = j;
        float t = u(rng);
        for (int k = 0; k < keys; ++k, t += gap(rng)) {
            const Interpolation how = kinds[rng() % 3];
            track.rotation.times.push_back(t);
            track.rotation.values.push_back(quatFromEulerXYZ(drawVec3(u, rng)));
            track.rotation.interpolation.push_back(how);
            if (j % 3 == 0) {
                track.translation.times.push_back(t);
                track.translation.values.push_back(drawVec3(u, rng));
                track.translation.interpolation.push_back(how);
            }
            if (j % 4 == 1 && k % 2 == 0) {
                track.scale.times.push_back(t);
                track.scale.values.emplace_back(1 + u(rng) * 0.2f, 1, 1);
                track.scale.interpolation.push_back(how);
            }
        }
        clip->duration = std::max(clip->duration, t);
        clip->tracks.push_back(std::move(track));
    }
    return clip;
}

void expectSame(const Pose& a, const Pose& b, float time) {
    ASSERT_EQ(a.size(), b.size());
    for (int j = 0; j < a.size(); ++j) {
        EXPECT_EQ(a[j].translation, b[j].translation) << "joint " << j << " t " << time;
        EXPECT_EQ(a[j].rotation.coeffs(), b[j].rotation.coeffs()) << "joint " << j << " t " << time;
        EXPECT_EQ(a[j].scale, b[j].scale) << "joint " << j << " t " << time;
    }
}

}  // namespace

TEST(SamplingJob, AgreesWithDirectEvaluationPlayingForward) {
    const Skeleton s = chainSkeleton(12);
    const ClipPtr clip = mixedClip(10, 40, 1);
    ClipSampler sampler(clip, s);
    Pose pose, direct;
    for (float t = -0.5f; t < clip->duration + 0.5f; t += 1.0f / 60) {
        sampler.sample(t, pose);
        evaluateClip(*clip, s, t, direct);
        expectSame(pose, direct, t);
    }
}

TEST(SamplingJob, AgreesWithDirectEvaluationBackwardAndJumping) {
    const Skeleton s = chainSkeleton(12);
    const ClipPtr clip = mixedClip(10, 40, 2);
    ClipSampler sampler(clip, s);
    Pose pose, direct;
    for (float t = clip->duration + 0.2f; t > -0.7f; t -= 1.0f / 45) {  // scrubbing back
        sampler.sample(t, pose);
        evaluateClip(*clip, s, t, direct);
        expectSame(pose, direct, t);
    }
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> any(-1.0f, clip->duration + 1.0f);
    for (int i = 0; i < 500; ++i) {
        const float t = any(rng);
        sampler.sample(t, pose);
        evaluateClip(*clip, s, t, direct);
        expectSame(pose, direct, t);
    }
}

TEST(SamplingJob, LeavesWhatTheClipDoesNotAnimateAtRest) {
    const Skeleton s = chainSkeleton(4);
    auto clip = std::make_shared<Clip>();
    JointTrack t;
    t.joint = 2;
    t.rotation = keyframes<Quat>({0, 1}, {Quat::Identity(), Quat(Eigen::AngleAxisf(1, Vec3::UnitZ()))}, Interpolation::Linear);
    clip->tracks.push_back(t);
    clip->duration = 1;
    ClipSampler sampler(clip, s);
    Pose pose;
    sampler.sample(0.5f, pose);
    ASSERT_EQ(pose.size(), 4);
    for (int j : {0, 1, 3}) EXPECT_TRUE(pose[j].nearlyEquals(s.joint(j).rest, 0)) << j;
    EXPECT_EQ(pose[2].translation, s.joint(2).rest.translation);  // rotation keyed, translation not
    EXPECT_NEAR(angleBetween(pose[2].rotation, Quat::Identity()), 0.5f, 1e-6f);
    // A pose edited between samples is overwritten, not accumulated.
    pose[0].translation = Vec3(9, 9, 9);
    sampler.sample(0.5f, pose);
    EXPECT_EQ(pose[0].translation, s.joint(0).rest.translation);
}

TEST(SamplingJob, RefusesClipsThatDoNotFit) {
    const Skeleton s = chainSkeleton(3);
    auto clip = std::make_shared<Clip>();
    clip->name = "bad";
    JointTrack t;
    t.joint = 3;
    t.rotation = keyframes<Quat>({0}, {Quat::Identity()}, Interpolation::Linear);
    clip->tracks.push_back(t);
    EXPECT_THROW(ClipSampler(clip, s), std::invalid_argument);
    EXPECT_NE(clipProblem(*clip, 3).find("joint 3"), std::string::npos) << clipProblem(*clip, 3);

    clip->tracks[0].joint = 1;
    EXPECT_EQ(clipProblem(*clip, 3), "");
    clip->tracks[0].rotation.times = {0.5f, 0.5f};
    clip->tracks[0].rotation.values = {Quat::Identity(), Quat::Identity()};
    clip->tracks[0].rotation.interpolation = {Interpolation::Linear, Interpolation::Linear};
    EXPECT_NE(clipProblem(*clip, 3).find("strictly increase"), std::string::npos) << clipProblem(*clip, 3);
    clip->tracks[0].rotation.times = {0.5f, 0.6f};
    clip->tracks[0].rotation.values[1] = Quat(0, 0, 0, 0);
    EXPECT_NE(clipProblem(*clip, 3).find("zero quaternion"), std::string::npos) << clipProblem(*clip, 3);
    clip->tracks[0].rotation.values[1] = Quat::Identity();
    clip->tracks[0].rotation.interpolation = {Interpolation::Cubic, Interpolation::Cubic};
    EXPECT_NE(clipProblem(*clip, 3).find("tangent"), std::string::npos) << clipProblem(*clip, 3);
    clip->tracks[0].rotation.interpolation = {Interpolation::Linear};
    EXPECT_NE(clipProblem(*clip, 3).find("interpolations"), std::string::npos) << clipProblem(*clip, 3);
    clip->tracks[0].rotation.interpolation.clear();
    clip->tracks[0].translation.times = {0};
    EXPECT_NE(clipProblem(*clip, 3).find("translation: 0 values"), std::string::npos) << clipProblem(*clip, 3);
    clip->tracks[0].translation.values = {Vec3(0, std::nanf(""), 0)};
    EXPECT_NE(clipProblem(*clip, 3).find("not finite"), std::string::npos) << clipProblem(*clip, 3);
    clip->tracks[0].translation = {};
    clip->duration = -1;
    EXPECT_NE(clipProblem(*clip, 3).find("duration"), std::string::npos) << clipProblem(*clip, 3);
}

TEST(SamplingJob, LastKeyTime) {
    Clip clip;
    clip.tracks.resize(2);
    clip.tracks[0].rotation = keyframes<Quat>({0, 1.5f}, {Quat::Identity(), Quat::Identity()}, Interpolation::Linear);
    clip.tracks[1].scale = keyframes<Vec3>({0.2f, 2.5f}, {Vec3::Ones(), Vec3::Ones()}, Interpolation::Linear);
    EXPECT_EQ(lastKeyTime(clip), 2.5f);
    EXPECT_EQ(lastKeyTime(Clip{}), 0.0f);
}
