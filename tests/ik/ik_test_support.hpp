// What the IK tests share: the characters they run on (course models, built-ins, random
// chains), random poses within reach (and within limits), and measures of a solved pose.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "core/builtin/builtin_characters.hpp"
#include "core/ik/ik_solver.hpp"
#include "core/ik/joint_limits.hpp"
#include "core/pose/forward_kinematics.hpp"
#include "core/pose/pose.hpp"
#include "test_support.hpp"
#include "random_draws.hpp"

namespace marionette::iktest {

// A chain of `n` joints hanging from a root at the origin, bones of random length (0.2 to
// 1) and direction, and random rest rotations, so the solvers cannot rely on identity frames.
inline Skeleton randomChain(int n, std::mt19937& rng) {
    std::uniform_real_distribution<float> length(0.2f, 1.0f), coord(-1.0f, 1.0f);
    std::vector<Joint> joints(n);
    for (int j = 0; j < n; ++j) {
        joints[j].name = "j" + std::to_string(j);
        joints[j].parent = j - 1;
        if (j > 0) {
            Vec3 d = drawVec3(coord, rng);
            if (d.norm() < 0.1f) d = Vec3::UnitY();
            joints[j].rest.translation = length(rng) * d.normalized();
        }
        joints[j].rest.rotation = Quat::UnitRandom();
    }
    return Skeleton::fromJoints(joints, "random chain");
}

inline Quat randomTurn(std::mt19937& rng, float maxAngle) {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    Vec3 axis = drawVec3(u, rng);
    if (axis.norm() < 1e-3f) axis = Vec3::UnitX();
    const float angle = maxAngle * std::abs(u(rng));
    return Quat(Eigen::AngleAxisf(angle, axis.normalized()));
}

// `pose` with each of `joints` turned at random by up to maxAngle (radians); within `limits`
// when given (the turn is clamped into the joint's range).
inline Pose turned(const Pose& pose, const std::vector<int>& joints, std::mt19937& rng, float maxAngle,
                   const JointLimits* limits = nullptr) {
    Pose out = pose;
    for (int j : joints) {
        Quat q = (out[j].rotation * randomTurn(rng, maxAngle)).normalized();
        if (limits) q = limits->clamp(j, q);
        out[j].rotation = q;
    }
    return out;
}

// A randomChain's reach: the sum of its bones, the distance of its tip when it is straight.
inline float chainReach(const Skeleton& chain) {
    float reach = 0;
    for (int j = 1; j < chain.size(); ++j) reach += chain.joint(j).rest.translation.norm();
    return reach;
}

// One goal for a randomChain's tip that moves every joint below the root, solved to 1e-4 of
// the chain's reach; the caller sets the target.
inline IkProblem tipProblem(const Skeleton& chain) {
    IkProblem problem;
    problem.settings.chainLength = chain.size() - 1;
    problem.settings.tolerance = 1e-4f * chainReach(chain);
    problem.goals.push_back({});
    problem.goals[0].effector = chain.size() - 1;
    return problem;
}

inline AffineList worldOf(const Skeleton& s, const Pose& pose) {
    AffineList w;
    forwardKinematics(s, pose, w);
    return w;
}

inline Vec3 positionOf(const Skeleton& s, const Pose& pose, int joint) { return worldOf(s, pose)[joint].translation(); }

// The joints above `effector` that a chain of `length` turns (no pins), top first.
inline std::vector<int> ancestors(const Skeleton& s, int effector, int length) {
    std::vector<int> out;
    for (int j = s.joint(effector).parent; j >= 0 && (length <= 0 || static_cast<int>(out.size()) < length);
         j = s.joint(j).parent)
        out.insert(out.begin(), j);
    return out;
}

// The largest rotation between two poses' joints, radians.
inline float largestTurn(const Pose& a, const Pose& b) {
    float most = 0.0f;
    for (int j = 0; j < a.size(); ++j) most = std::max(most, a[j].rotation.angularDistance(b[j].rotation));
    return most;
}

// Depth in the tree (the root is 0).
inline int depthOf(const Skeleton& s, int j) {
    int d = 0;
    for (int p = s.joint(j).parent; p >= 0; p = s.joint(p).parent) ++d;
    return d;
}

struct NamedSkeleton {
    std::string name;
    Skeleton skeleton;
};

// The course models' and the built-ins' skeletons, and three random chains.
inline std::vector<NamedSkeleton> testSkeletons() {
    std::vector<NamedSkeleton> out;
    for (int n = 1; n <= 4; ++n) out.push_back({"Model" + std::to_string(n), loadCourseModel(n)->skeleton});
    for (const std::string& name : builtinCharacterNames()) out.push_back({name, makeBuiltinCharacter(name)->skeleton});
    std::mt19937 rng(7);
    for (int n : {4, 6, 9}) out.push_back({"chain" + std::to_string(n), randomChain(n, rng)});
    return out;
}

}  // namespace marionette::iktest
