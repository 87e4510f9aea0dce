// What the animation tests share: small skeletons and hand-made clips.
#pragma once

#include <vector>

#include "core/anim/clip.hpp"
#include "core/rig/skeleton.hpp"

namespace marionette::test {

// A chain of n joints, each one unit above its parent along y.
inline Skeleton chainSkeleton(int n) {
    std::vector<Joint> joints(static_cast<std::size_t>(n));
    for (int j = 0; j < n; ++j) {
        joints[j].name = "j" + std::to_string(j);
        joints[j].parent = j - 1;
        if (j > 0) joints[j].rest.translation = Vec3(0, 1, 0);
    }
    return Skeleton::fromJoints(std::move(joints));
}

template <class T>
Keyframes<T> keyframes(std::vector<float> times, std::vector<T> values, Interpolation how) {
    Keyframes<T> k;
    k.times = std::move(times);
    k.values = std::move(values);
    k.interpolation.assign(k.times.size(), how);
    return k;
}

// The angle of the rotation between a and b, accurate for tiny angles too (acos is not).
inline float angleBetween(const Quat& a, const Quat& b) {
    const Eigen::Quaterniond d = a.cast<double>().normalized().conjugate() * b.cast<double>().normalized();
    return static_cast<float>(2.0 * std::atan2(d.vec().norm(), std::abs(d.w())));
}

}  // namespace marionette::test
