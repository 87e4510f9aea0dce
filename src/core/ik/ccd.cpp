// Cyclic coordinate descent: from the joint nearest the effector up to the top of the
// chain, each joint turns so that the effector points at the target as seen from it, then
// through its limits; sweeps repeat until the effector is within the tolerance, or a sweep
// no longer brings it closer (out of reach, or held by the limits). Only the effector's
// position is tracked during a sweep (the joints above the one turning have not moved), so
// a sweep costs one pass over the chain. Near full extension CCD converges slowly (each
// joint only aims; none is asked to unfold the chain), hence the generous default of sweeps.
#include <cmath>

#include "core/ik/chain_solver.hpp"
#include "core/ik/joint_limits.hpp"

namespace marionette::ik {

namespace {

class CcdSolver final : public ChainSolver {
public:
    CcdSolver() : ChainSolver(findIkSolver("ccd")->defaultIterations, 0) {}

protected:
    ChainResult solveChain(ChainPose& chain, const ChainGoal& goal) override {
        const int n = chain.size();
        double distance = (chain.effector() - goal.target).norm();
        const double stall = 1e-12 * chain.reach();
        int sweeps = 0;
        while (n > 0 && distance > goal.tolerance && sweeps < goal.iterations) {
            ++sweeps;
            Vec3d effector = chain.effector();
            int top = n - 1;
            for (int k = n - 1; k >= 0; --k) {
                top = k;
                const Vec3d& p = chain.position(k);
                const Quatd turned = chain.turn(k, shortestArc(effector - p, goal.target - p), goal.limits);
                effector = p + turned * (effector - p);
                if ((effector - goal.target).norm() <= goal.tolerance) break;
            }
            chain.forward(top);
            const double before = distance;
            distance = (chain.effector() - goal.target).norm();
            if (std::abs(before - distance) <= stall) break;
        }
        return {distance, sweeps};
    }
};

}  // namespace

}  // namespace marionette::ik

namespace marionette {
std::unique_ptr<IkSolver> makeCcdSolver() { return std::make_unique<ik::CcdSolver>(); }
}  // namespace marionette
