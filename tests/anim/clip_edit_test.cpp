// Editing clips key by key (the timeline's and the curve editor's edits): each edit keeps the
// clip valid and changes only what it says.
#include <gtest/gtest.h>

#include "anim_test_support.hpp"
#include "core/anim/clip_check.hpp"
#include "core/anim/clip_edit.hpp"
#include "core/anim/clip_evaluation.hpp"

using namespace marionette;
using namespace marionette::test;

namespace {

Pose posed(const Skeleton& s, std::initializer_list<std::pair<int, Vec3>> angles) {
    Pose p = Pose::rest(s);
    for (const auto& [j, e] : angles) setJointEuler(s, p, j, e);
    return p;
}

const int kAll[] = {0, 1, 2};

}  // namespace

TEST(ClipEdit, SetKeysThenPlayThem) {
    const Skeleton s = chainSkeleton(3);
    const Pose a = posed(s, {{1, Vec3(0, 0, 0.5f)}}), b = posed(s, {{1, Vec3(0, 0, -0.5f)}, {2, Vec3(0.3f, 0, 0)}});
    const int one[] = {1};
    Clip c = setKeys(Clip{}, s, one, a, 0.0f);
    c = setKeys(c, s, kAll, b, 2.0f, Interpolation::Linear);
    EXPECT_EQ(clipProblem(c, s.size()), "");
    EXPECT_FLOAT_EQ(c.duration, 2.0f);
    EXPECT_TRUE(evaluateClip(c, s, 0).nearlyEquals(posed(s, {{1, Vec3(0, 0, 0.5f)}, {2, Vec3(0.3f, 0, 0)}}), 1e-6f));
    EXPECT_TRUE(evaluateClip(c, s, 2).nearlyEquals(b, 1e-6f));
    EXPECT_NEAR(jointEuler(s, evaluateClip(c, s, 1), 1).z(), 0.0f, 1e-6f);  // spline of two keys: halfway
    // Keying again at a time replaces that key.
    c = setKeys(c, s, one, a, 2.0f);
    EXPECT_NEAR(jointEuler(s, evaluateClip(c, s, 2), 1).z(), 0.5f, 1e-6f);
    EXPECT_EQ(keyTimes(c), (std::vector<float>{0, 2}));
}

TEST(ClipEdit, ANewChannelKeepsTheRestAtTheJointsOtherKeys) {
    const Skeleton s = chainSkeleton(2);
    const int one[] = {1};
    Clip c = setKeys(Clip{}, s, one, Pose::rest(s), 0.0f);
    c = setKeys(c, s, one, posed(s, {{1, Vec3(0.2f, 0, 0)}}), 1.0f);
    Pose moved = Pose::rest(s);
    moved[1].translation = Vec3(0, 3, 0);
    c = setKeys(c, s, one, moved, 0.5f);
    EXPECT_EQ(evaluateClip(c, s, 0)[1].translation, s.joint(1).rest.translation);
    EXPECT_EQ(evaluateClip(c, s, 1)[1].translation, s.joint(1).rest.translation);
    EXPECT_EQ(evaluateClip(c, s, 0.5f)[1].translation, Vec3(0, 3, 0));
    // A joint that only turns gets no translation channel at all.
    const int zero[] = {0};
    const Clip turns = setKeys(Clip{}, s, zero, posed(s, {{0, Vec3(0, 1, 0)}}), 0.0f);
    EXPECT_TRUE(turns.tracks.at(0).translation.empty());
    EXPECT_TRUE(turns.tracks.at(0).scale.empty());
}

TEST(ClipEdit, DeleteMoveAndInterpolation) {
    const Skeleton s = chainSkeleton(3);
    Clip c;
    for (float t : {0.0f, 1.0f, 2.0f}) c = setKeys(c, s, kAll, posed(s, {{2, Vec3(t, 0, 0)}}), t);
    const int two[] = {2};
    EXPECT_EQ(keyTimes(c, two), (std::vector<float>{0, 1, 2}));
    // Move: stops short of the neighbours, other joints untouched.
    Clip m = moveKeys(c, two, 1.0f, 5.0f);
    ASSERT_EQ(keyTimes(m, two).size(), 3u);
    EXPECT_LT(keyTimes(m, two)[1], 2.0f);
    EXPECT_GT(keyTimes(m, two)[1], 1.9f);
    const int zero[] = {0};
    EXPECT_EQ(keyTimes(m, zero), (std::vector<float>{0, 1, 2}));
    EXPECT_EQ(clipProblem(m, s.size()), "");
    m = moveKeys(c, two, 1.0f, 0.5f);
    EXPECT_NEAR(jointEuler(s, evaluateClip(m, s, 0.5f), 2).x(), 1.0f, 1e-5f);
    // Interpolation of one key.
    Clip i = setInterpolation(c, two, 1.0f, Interpolation::Step);
    Interpolation how{};
    ASSERT_TRUE(keyInterpolation(i, 2, 1.0f, how));
    EXPECT_EQ(how, Interpolation::Step);
    EXPECT_NEAR(jointEuler(s, evaluateClip(i, s, 1.9f), 2).x(), 1.0f, 1e-6f);
    ASSERT_TRUE(keyInterpolation(setInterpolation(c, two, 1.0f, Interpolation::Cubic), 2, 1.0f, how));
    EXPECT_EQ(how, Interpolation::Spline);  // no tangents to be cubic with: refused
    // Delete: the last key goes, the duration shrinks; a joint with no keys left loses its track.
    Clip d = deleteKeys(c, kAll, 2.0f);
    EXPECT_FLOAT_EQ(d.duration, 1.0f);
    d = deleteKeys(deleteKeys(d, two, 0.0f), two, 1.0f);
    for (const JointTrack& t : d.tracks) EXPECT_NE(t.joint, 2);
}

TEST(ClipEdit, CurveKeysDragInTimeAndValue) {
    const Skeleton s = chainSkeleton(2);
    const int one[] = {1};
    Clip c;
    for (float t : {0.0f, 1.0f, 2.0f}) c = setKeys(c, s, one, posed(s, {{1, Vec3(0.1f * t, 0.2f, 0.3f * t)}}), t);
    EXPECT_TRUE(hasCurve(c, 1, CurveChannel::Rz));
    EXPECT_FALSE(hasCurve(c, 1, CurveChannel::Tx));
    EXPECT_NEAR(curveValue(c, s, 1, CurveChannel::Rz, 1.0f), 0.3f, 1e-6f);
    const Clip d = setCurveKey(c, s, 1, CurveChannel::Rz, 1.0f, 1.2f, -0.4f);
    EXPECT_NEAR(curveValue(d, s, 1, CurveChannel::Rz, 1.2f), -0.4f, 1e-5f);
    EXPECT_NEAR(curveValue(d, s, 1, CurveChannel::Rx, 1.2f), 0.1f, 1e-5f);  // the other angles kept
    EXPECT_NEAR(curveValue(d, s, 1, CurveChannel::Ry, 1.2f), 0.2f, 1e-5f);
    EXPECT_EQ(keyTimes(d), (std::vector<float>{0, 1.2f, 2}));
}
