// A pose: the only thing a user edits. A plain value that can be saved, interpolated,
// undone, or handed to another instance of the same character.
//
// Each joint's current local transform is   restLocal(j) * Rotate(rotations[j]),
// and the root is additionally moved by rootOffset (in its parent space, i.e. world).
// For a .skel joint (rest = translation only) this is exactly the assignment's
// Translate(t) * R with R = Rz*Ry*Rx of the slider angles.
#pragma once

#include <vector>

#include "core/math.hpp"

namespace marionette {

class Skeleton;

struct Pose {
    std::vector<Quat> rotations;  // one per joint, identity = bind pose
    Vec3 rootOffset = Vec3::Zero();

    static Pose identity(int jointCount) { return Pose{std::vector<Quat>(jointCount, Quat::Identity()), Vec3::Zero()}; }
    int size() const { return static_cast<int>(rotations.size()); }

    void setEuler(int joint, const Vec3& euler) { rotations[joint] = quatFromEulerXYZ(euler); }
    Vec3 euler(int joint) const { return eulerXYZFromQuat(rotations[joint]); }
    bool isIdentity(float tolerance = 1e-7f) const;
};

// A joint's current local transform under a pose.
Affine poseLocal(const Skeleton& skeleton, const Pose& pose, int joint);

// Forward kinematics: local -> joint-to-world T_j for every joint, walking the hierarchy
// with the matrix stack. `out` is resized to the joint count.
void forwardKinematics(const Skeleton& skeleton, const Pose& pose, AffineList& out);

}  // namespace marionette
