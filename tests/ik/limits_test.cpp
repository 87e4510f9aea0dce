// Joint limits and .limits files: the clamp keeps rotations in range (and leaves those
// inside alone), the file reads by name or index with file:line errors, round-trips, and
// the built-ins' limits read and hold their rest pose.
#include <gtest/gtest.h>

#include <random>

#include "core/builtin/builtin_limits.hpp"
#include "core/io/limits/limits_file.hpp"
#include "ik_test_support.hpp"

namespace marionette {
namespace {

using namespace iktest;

Skeleton threeJoints() {
    std::vector<Joint> joints(3);
    joints[0].name = "root";
    joints[1].name = "elbow";
    joints[1].parent = 0;
    joints[1].rest.translation = Vec3(1, 0, 0);
    joints[1].rest.rotation = Quat(Eigen::AngleAxisf(0.4f, Vec3::UnitY()));
    joints[2].name = "7";  // a name that looks like an index
    joints[2].parent = 1;
    joints[2].rest.translation = Vec3(0, 1, 0);
    return Skeleton::fromJoints(joints, "three");
}

TEST(JointLimits, EulerRangesClampEachAngleAndLeaveRotationsInsideAlone) {
    const Skeleton s = threeJoints();
    JointLimits limits(s);
    limits.set(1, JointLimit::euler(Vec3(-10, -20, 0), Vec3(30, 40, 0)));
    std::mt19937 rng(1);
    for (int k = 0; k < 500; ++k) {
        const Quat q = (s.joint(1).rest.rotation * randomTurn(rng, 3.1f)).normalized();
        const Quat c = limits.clamp(1, q);
        EXPECT_LT(limits.excessDegrees(1, c), 1e-3) << k;
        const Vec3 e = jointEuler(s, [&] { Pose p = Pose::rest(s); p[1].rotation = c; return p; }(), 1) * (180 / 3.14159265f);
        EXPECT_LT(std::abs(e.z()), 1e-2f) << "z is locked";
        if (limits.excessDegrees(1, q) == 0) {
            EXPECT_LT(c.angularDistance(q), 1e-6f) << "inside: unchanged";
        }
    }
    // On top of the rest rotation: the rest itself is inside, and 50 degrees about x is not.
    EXPECT_EQ(limits.excessDegrees(1, s.joint(1).rest.rotation), 0.0);
    const Quat tooFar = s.joint(1).rest.rotation * Quat(Eigen::AngleAxisf(50 * 3.14159265f / 180, Vec3::UnitX()));
    EXPECT_NEAR(limits.excessDegrees(1, tooFar), 20.0, 1e-3);
    const Quat clamped = limits.clamp(1, tooFar);
    EXPECT_NEAR(clamped.angularDistance(s.joint(1).rest.rotation), 30 * 3.14159265f / 180, 1e-4f);
    // An unlimited joint turns freely.
    EXPECT_EQ(limits.clamp(0, tooFar).coeffs(), tooFar.coeffs());
}

TEST(JointLimits, InGimbalLockEveryEulerSplitOfTheRotationCounts) {
    // At y = 90 degrees only x - z is fixed: (0.4, 90, 100) is (-99.6, 90, 0) is (0, 90, 99.6).
    // With x limited to [-1e-3, 0.5] and z free, the rotation is inside its range, and a
    // clamped rotation stays clamped (the fuzzer's first find).
    const Skeleton s = threeJoints();
    JointLimits limits(s);
    limits.set(1, JointLimit::euler(Vec3(-1e-3f, -90, -180), Vec3(0.5f, 90, 180)));
    const float degree = 3.14159265f / 180;
    const Quat locked = s.joint(1).rest.rotation * quatFromEulerXYZ(Vec3(0.4f, 90, 100) * degree);
    EXPECT_LT(limits.excessDegrees(1, locked), 1e-3);
    EXPECT_LT(limits.clamp(1, locked).angularDistance(locked), 1e-5f);
    std::mt19937 rng(3);
    for (int k = 0; k < 300; ++k) {
        const Quat q = (s.joint(1).rest.rotation * randomTurn(rng, 3.1f)).normalized();
        const Quat c = limits.clamp(1, q);
        EXPECT_LT(limits.excessDegrees(1, c), 1e-3) << k;
        EXPECT_LT(limits.clamp(1, c).angularDistance(c), 1e-5f) << "clamping twice changes nothing";
    }
}

TEST(JointLimits, SwingConeAndTwistAreKept) {
    const Skeleton s = threeJoints();
    JointLimits limits(s);
    limits.set(1, JointLimit::swingTwist(30, -10, 20));
    const Vec3 axis = limits.twistAxis(1);
    EXPECT_TRUE(axis.isApprox(Vec3::UnitY())) << "towards the child";
    std::mt19937 rng(2);
    for (int k = 0; k < 500; ++k) {
        const Quat q = (s.joint(1).rest.rotation * randomTurn(rng, 3.1f)).normalized();
        const Quat c = limits.clamp(1, q);
        EXPECT_LT(limits.excessDegrees(1, c), 1e-3) << k;
        // The bone stays within the cone around its rest direction.
        const Vec3 bone = (s.joint(1).rest.rotation.conjugate() * c) * axis;
        EXPECT_GE(bone.dot(axis), std::cos(30.001f * 3.14159265f / 180)) << k;
    }
    const Quat twist = s.joint(1).rest.rotation * Quat(Eigen::AngleAxisf(45 * 3.14159265f / 180, axis));
    EXPECT_NEAR(limits.excessDegrees(1, twist), 25.0, 1e-3);
}

TEST(LimitsFile, ReadsByNameOrIndexWithComments) {
    const Skeleton s = threeJoints();
    const JointLimits l = parseLimits("# limits\n"
                                      "elbow -10 30  -20 40  0 0   # an elbow\n"
                                      "\n"
                                      "0 cone 45 twist -30 30\n"
                                      "7 -1 1 -2 2 -3 3\n",
                                      "arm.limits", s);
    EXPECT_EQ(l[1], JointLimit::euler(Vec3(-10, -20, 0), Vec3(30, 40, 0)));
    EXPECT_EQ(l[0], JointLimit::swingTwist(45, -30, 30));
    EXPECT_EQ(l[2], JointLimit::euler(Vec3(-1, -2, -3), Vec3(1, 2, 3))) << "the name '7' wins over index 7";
    EXPECT_EQ(l.limitedCount(), 3);
}

TEST(LimitsFile, ErrorsNameTheFileAndLine) {
    const Skeleton s = threeJoints();
    auto parse = [&](const char* text) { return [&s, text] { parseLimits(text, "arm.limits", s); }; };
    expectInputError(parse("elbow 0 1 0 1 0\n"), 1, "got 6 fields");
    expectInputError(parse("# ok\nwrist 0 1 0 1 0 1\n"), 2, "no joint 'wrist'");
    expectInputError(parse("3 0 1 0 1 0 1\n"), 1, "no joint '3'");
    expectInputError(parse("elbow 30 10 0 1 0 1\n"), 1, "x: the minimum 30 is above the maximum 10");
    expectInputError(parse("elbow 0 1 0 1 0 x\n"), 1, "zmax");
    expectInputError(parse("elbow 0 1 0 1 0 400\n"), 1, "outside [-360, 360]");
    expectInputError(parse("elbow 0 1 0 1 0 1\nelbow 0 1 0 1 0 1\n"), 2, "limited twice (first on line 1)");
    expectInputError(parse("root cone 200 twist 0 1\n"), 1, "swing '200' is outside [0, 180]");
    expectInputError(parse("root cone 20 twist 5 1\n"), 1, "twist: the minimum 5 is above the maximum 1");
    expectInputError(parse("root cone 20 spin 0 1\n"), 1, "JOINT cone SWING twist TMIN TMAX");
    expectInputError(parse("root 0 nan 0 1 0 1\n"), 1, "xmax");
    expectInputError([&] { readLimits("/nonexistent/x.limits", s); }, 0, "/nonexistent/x.limits");
}

TEST(LimitsFile, WhatIsWrittenReadsBackTheSame) {
    const Skeleton s = threeJoints();
    JointLimits l(s);
    l.set(0, JointLimit::swingTwist(12.5f, -0.1f, 33.3f));
    l.set(1, JointLimit::euler(Vec3(-1e-3f, -90, -180), Vec3(0.1f, 90, 359.9f)));
    l.set(2, JointLimit::euler(Vec3::Zero(), Vec3::Zero()));
    const std::string text = formatLimits(l, s);
    EXPECT_EQ(parseLimits(text, "written.limits", s), l) << text;
    EXPECT_NE(text.find("\n7 0 0 0 0 0 0\n"), std::string::npos) << "the name '7' reads back: " << text;
}

TEST(BuiltinLimits, EveryBuiltInHasLimitsThatHoldItsRestPose) {
    for (const std::string& name : builtinCharacterNames()) {
        const CharacterPtr c = makeBuiltinCharacter(name);
        const std::optional<JointLimits> l = builtinLimits(*c);
        ASSERT_TRUE(l.has_value()) << name;
        EXPECT_GE(l->limitedCount(), 3) << name;
        for (int j = 0; j < c->skeleton.size(); ++j)
            EXPECT_EQ(l->excessDegrees(j, c->skeleton.joint(j).rest.rotation), 0.0) << name << " " << j;
    }
    // A course model is not a built-in, whatever its name.
    if (haveCourseData()) {
        EXPECT_FALSE(builtinLimits(*loadCourseModel(1)).has_value());
    }
    EXPECT_TRUE(builtinLimitsText("Model1").empty());
}

TEST(BuiltinLimits, TheHumanElbowBendsOneWay) {
    const CharacterPtr c = makeBuiltinCharacter("humanoid");
    const JointLimits l = *builtinLimits(*c);
    const int elbow = c->skeleton.find("l_elbow");
    const float degree = 3.14159265f / 180;
    // Forward (the forearm towards +z) is the way it bends; backward is not.
    EXPECT_EQ(l.excessDegrees(elbow, quatFromEulerXYZ(Vec3(0, -90 * degree, 0))), 0.0);
    EXPECT_NEAR(l.excessDegrees(elbow, quatFromEulerXYZ(Vec3(0, 30 * degree, 0))), 30.0, 1e-3);
}

}  // namespace
}  // namespace marionette
