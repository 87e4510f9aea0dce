// The analytic two-bone solve on a chain of two joints (see two_bone.cpp). The chain's
// joint 0 is the top (shoulder, hip), joint 1 the middle (elbow, knee), its effector the end.
#pragma once

#include "core/ik/chain_pose.hpp"

namespace marionette {
class JointLimits;
}

namespace marionette::ik {

struct TwoBoneOptions {
    // A point the middle joint bends towards; null: keep the plane the chain bends in now.
    const Vec3d* pole = nullptr;
    // The fraction of the reach, before full extension, approached softly (0: exact).
    double softness = 0;
    const JointLimits* limits = nullptr;  // applied to the result of each turn
};

// Turns the chain so its effector reaches `target` exactly when it is within reach (and
// outside the soft zone); a target beyond reach gets the chain straight towards it. Returns
// the distance left. Chains of one usable bone are aimed. No allocation.
double solveTwoBone(ChainPose& chain, const Vec3d& target, const TwoBoneOptions& options);

}  // namespace marionette::ik
