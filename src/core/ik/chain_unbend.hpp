// Opening a chain's bends so that its effector lies a given distance from its top joint:
// what aiming alone (CCD's sweeps) does badly near full extension, where turning a joint to
// point at the target barely changes how far the effector reaches. Turning joint k (below
// the top) about the normal of the triangle top, joint k, effector changes that distance
// and nothing else that matters: the law of cosines gives the exact angle. The top joint
// then aims the effector at the target without changing the distance.
#pragma once

#include <vector>

#include "core/ik/chain_pose.hpp"

namespace marionette {
class JointLimits;
}

namespace marionette::ik {

class ChainUnbender {
public:
    // Opens the bends below the top, the largest first, until the effector is `wanted` from
    // the top joint (exactly, when one joint's turn can reach it) or every bend has been
    // opened as far as it goes (and its limits allow). Returns the distance it got to.
    // Leaves the chain's positions current. No allocation once grown to the chain's size.
    double open(ChainPose& chain, double wanted, const JointLimits* limits);
    // Grows the scratch space for a chain of n joints, so that open() never allocates (a
    // solver calls it on every chain, whether or not it comes to unbend it).
    void reserve(int n) {
        order_.reserve(n);
        bend_.reserve(n);
    }

private:
    std::vector<int> order_;
    std::vector<double> bend_;
};

// Turns the top joint so that the effector points at the target from it (the distance
// between them does not change). Returns the distance left to the target.
double aimTop(ChainPose& chain, const Vec3d& target, const JointLimits* limits);

}  // namespace marionette::ik
