// The skeleton the pose and keyframe targets read their inputs against: a chain of `n`
// joints one unit apart along y, the first with a rest rotation (and `rootScale`), so that
// what the input gives applies on top of a rest that is not the identity.
#pragma once

#include <utility>
#include <vector>

#include "core/rig/skeleton.hpp"

namespace marionette::fuzz {

inline Skeleton restChain(int n, const Vec3& rootScale = Vec3::Ones()) {
    std::vector<Joint> joints(static_cast<std::size_t>(n));
    for (int j = 1; j < n; ++j) {
        joints[j].parent = j - 1;
        joints[j].rest.translation = Vec3(0, 1, 0);
    }
    joints[0].rest.rotation = Quat(Eigen::AngleAxisf(0.3f, Vec3::UnitY()));
    joints[0].rest.scale = rootScale;
    return Skeleton::fromJoints(std::move(joints));
}

}  // namespace marionette::fuzz
