// A chain's forward kinematics in double precision: what CCD, FABRIK and two-bone turn.
//
// Joint k of the chain (0 = the top) has its local translation, rotation and scale from the
// pose; the chain hangs from the top's parent, whose world transform stays fixed; the
// effector hangs from the last joint by its local translation. turn() rotates a joint by a
// world rotation about itself (through the joint limits, when given), and corrections()
// says what each joint's local rotation must be multiplied by to get there:
// rotation' = rotation * correction. No allocation once the vectors have grown to a chain's
// size.
#pragma once

#include <span>
#include <vector>

#include "core/ik/rotation_math.hpp"
#include "core/pose/pose.hpp"
#include "core/rig/skeleton.hpp"

namespace marionette {

class JointLimits;

namespace ik {

class ChainPose {
public:
    // `joints`: the chain, top first, each the parent of the next; `effector` a child of the last.
    void load(const Skeleton& skeleton, const Pose& pose, const AffineList& world, std::span<const int> joints,
              int effector);

    int size() const { return static_cast<int>(joints_.size()); }
    int joint(int k) const { return joints_[k]; }
    // World position of chain joint k; k = size() is the effector.
    const Vec3d& position(int k) const { return position_[k]; }
    const Vec3d& effector() const { return position_.back(); }
    // World rotation of joint k's frame, and of the frame it hangs from (k = 0: the top's parent).
    const Quatd& frame(int k) const { return frame_[k + 1]; }
    const Quatd& parentFrame(int k) const { return frame_[k]; }
    const Quatd& localRotation(int k) const { return rotation_[k]; }
    // Length of the bone from joint k to the next (or to the effector): fixed by the pose.
    double boneLength(int k) const { return (position_[k + 1] - position_[k]).norm(); }
    double reach() const;  // the sum of the bone lengths

    // Sets joint k's local rotation (through the limits) and its frame; what lies below k
    // is stale until forward(k). Returns the world rotation the joint actually turned by.
    Quatd setLocalRotation(int k, const Quatd& rotation, const JointLimits* limits);
    // Turns joint k by the world rotation `delta` about itself (see setLocalRotation).
    Quatd turn(int k, const Quatd& delta, const JointLimits* limits);
    // Recomputes the positions and frames below joint k, and the effector's place, from
    // joint k's frame (which setLocalRotation keeps current).
    void forward(int k = 0);

    // Chain joint k's world transform now (what forward kinematics of the corrected pose
    // gives it, to float rounding): the solver writes it back instead of recomputing it.
    Affine world(int k) const {
        Affine a = Affine::Identity();
        a.linear() = linear_[k + 1].cast<float>();
        a.translation() = position_[k].cast<float>();
        return a;
    }

    // One correction per chain joint: its local rotation now is its rotation at load() times it.
    void corrections(std::span<Quat> out) const;

private:
    std::vector<int> joints_;
    std::vector<Vec3d> translation_, scale_;
    std::vector<Quatd> rotation_, loaded_;
    // Index 0 is the top's parent; k + 1 is chain joint k. position_ has the effector last.
    std::vector<Quatd> frame_;
    std::vector<Mat3d> linear_;
    std::vector<Vec3d> position_;
    Vec3d effectorTranslation_ = Vec3d::Zero();
    // The last top's parent's world linear part and the rotation made of it.
    int cachedParent_ = -1;
    Mat3 cachedLinear_ = Mat3::Zero();
    Quatd cachedFrame_ = Quatd::Identity();
};

}  // namespace ik
}  // namespace marionette
