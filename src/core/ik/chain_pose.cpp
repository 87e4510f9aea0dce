#include "core/ik/chain_pose.hpp"

#include <cassert>

#include "core/ik/joint_limits.hpp"

namespace marionette::ik {

void ChainPose::load(const Skeleton& skeleton, const Pose& pose, const AffineList& world, std::span<const int> joints,
                     int effector) {
    const std::size_t n = joints.size();
    joints_.assign(joints.begin(), joints.end());
    translation_.resize(n);
    scale_.resize(n);
    rotation_.resize(n);
    loaded_.resize(n);
    frame_.resize(n + 1);
    linear_.resize(n + 1);
    position_.resize(n + 1);
    for (std::size_t k = 0; k < n; ++k) {
        const Transform& t = pose[joints_[k]];
        translation_[k] = toDouble(t.translation);
        scale_[k] = toDouble(t.scale);
        rotation_[k] = loaded_[k] = toDouble(t.rotation).normalized();
    }
    effectorTranslation_ = toDouble(pose[effector].translation);
    const int top = n > 0 ? joints_[0] : effector;
    const int parent = skeleton.joint(top).parent;
    if (parent >= 0) {
        // The frame the chain hangs from rarely moves between solves (a drag turns the arm,
        // not the chest): its rotation is taken apart again only when its matrix changed.
        const Mat3 linear = world[parent].linear();
        if (parent != cachedParent_ || linear != cachedLinear_) {
            cachedParent_ = parent;
            cachedLinear_ = linear;
            cachedFrame_ = rotationOf(linear.cast<double>());
        }
        linear_[0] = linear.cast<double>();
        frame_[0] = cachedFrame_;
    } else {
        linear_[0] = Mat3d::Identity();
        frame_[0] = Quatd::Identity();
    }
    // Where the top (or, for an empty chain, the effector) stands: world from the pose.
    if (n == 0) {
        position_[0] = world[effector].translation().cast<double>();
        return;
    }
    position_[0] = world[top].translation().cast<double>();
    frame_[1] = frame_[0] * rotation_[0];
    linear_[1] = linear_[0] * rotation_[0].toRotationMatrix() * scale_[0].asDiagonal();
    forward(0);
}

double ChainPose::reach() const {
    double sum = 0;
    for (int k = 0; k < size(); ++k) sum += boneLength(k);
    return sum;
}

Quatd ChainPose::setLocalRotation(int k, const Quatd& rotation, const JointLimits* limits) {
    const Quatd before = frame_[k + 1];
    rotation_[k] = limits ? limits->clamp(joints_[k], rotation.normalized()) : rotation.normalized();
    frame_[k + 1] = frame_[k] * rotation_[k];
    linear_[k + 1] = linear_[k] * rotation_[k].toRotationMatrix() * scale_[k].asDiagonal();
    return frame_[k + 1] * before.conjugate();
}

Quatd ChainPose::turn(int k, const Quatd& delta, const JointLimits* limits) {
    // The frame turns by delta: frame' = delta * frame = frame * (frame^-1 delta frame).
    const Quatd& f = frame_[k + 1];
    return setLocalRotation(k, rotation_[k] * (f.conjugate() * delta * f), limits);
}

void ChainPose::forward(int k) {
    // Joint k's own frame is current (load, setLocalRotation); everything below it follows.
    // Products of unit quaternions stay unit to double rounding: no renormalizing here.
    const int n = size();
    for (int i = k + 1; i < n; ++i) {
        position_[i] = position_[i - 1] + linear_[i] * translation_[i];
        frame_[i + 1] = frame_[i] * rotation_[i];
        linear_[i + 1] = linear_[i] * rotation_[i].toRotationMatrix() * scale_[i].asDiagonal();
    }
    if (n > 0) position_[n] = position_[n - 1] + linear_[n] * effectorTranslation_;
}

void ChainPose::corrections(std::span<Quat> out) const {
    assert(static_cast<int>(out.size()) >= size());
    for (int k = 0; k < size(); ++k) out[k] = (loaded_[k].conjugate() * rotation_[k]).normalized().cast<float>();
}

}  // namespace marionette::ik
