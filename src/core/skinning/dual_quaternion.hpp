// Unit dual quaternions for dual quaternion skinning (Kavan et al. 2007): a rigid
// transform x -> R x + t as real = q (the rotation) and dual = 0.5 * (0, t) * q.
#pragma once

#include "core/math.hpp"

namespace marionette {

struct DualQuat {
    Quat real = Quat::Identity();
    Quat dual = Quat(0, 0, 0, 0);
};

// The rigid part of m. A dual quaternion holds no scale: the columns of m's linear part
// are normalized first, so scale (and any shear) is dropped and the rotation and
// translation are kept. Skinning a scaled joint with DQS therefore moves its vertices
// rigidly; use LBS for joints that scale.
DualQuat dualQuatFromTransform(const Affine& m);

// The transform a unit dual quaternion stands for.
Affine transformFromDualQuat(const DualQuat& dq);

}  // namespace marionette
