#include "core/pose.hpp"

#include <cassert>

#include "core/matrix_stack.hpp"
#include "core/skeleton.hpp"

namespace marionette {

bool Pose::isIdentity(float tolerance) const {
    if (rootOffset.squaredNorm() > tolerance * tolerance) return false;
    for (const Quat& q : rotations)
        if (std::abs(std::abs(q.w()) - 1.0f) > tolerance) return false;
    return true;
}

Affine poseLocal(const Skeleton& skeleton, const Pose& pose, int joint) {
    Affine local = skeleton.restLocal(joint);
    if (joint < pose.size()) local.rotate(pose.rotations[joint]);
    if (joint == skeleton.root()) local.pretranslate(pose.rootOffset);
    return local;
}

void forwardKinematics(const Skeleton& skeleton, const Pose& pose, AffineList& out) {
    assert(pose.size() == 0 || pose.size() == skeleton.size());
    out.resize(skeleton.size());
    MatrixStack stack;
    stack.reserve(64);
    skeleton.walk(
        [&](int j) {
            stack.push(poseLocal(skeleton, pose, j));
            out[j] = Affine(stack.top());
        },
        [&](int) { stack.pop(); });
}

}  // namespace marionette
