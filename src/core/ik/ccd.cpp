// Cyclic coordinate descent: from the joint nearest the effector up to the top of the
// chain, each joint turns so that the effector points at the target as seen from it, then
// through its limits; sweeps repeat until the effector is within the tolerance, or a sweep
// no longer brings it closer (out of reach, or held by the limits). Only the effector's
// position is tracked during a sweep (the joints above the one turning have not moved), so
// a sweep costs one pass over the chain. Near full extension aiming alone crawls (each joint
// only aims; none is asked to unfold the chain: hundreds of sweeps): when a sweep gains less
// than half of what was left and the effector is nearer the top than the target is, the
// bends are opened to the target's distance (chain_unbend.hpp) and the top aims, which
// without limits reaches the target exactly.
#include <cmath>

#include "core/ik/chain_solver.hpp"
#include "core/ik/chain_unbend.hpp"
#include "core/ik/joint_limits.hpp"

namespace marionette::ik {

namespace {

class CcdSolver final : public ChainSolver {
public:
    CcdSolver() : ChainSolver(findIkSolver("ccd")->defaultIterations, 0) {}

protected:
    ChainResult solveChain(ChainPose& chain, const ChainGoal& goal) override {
        const int n = chain.size();
        unbender_.reserve(n);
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
            if (goal.mayUnbend && distance > goal.tolerance && distance > 0.5 * before) {
                const double wanted = (goal.target - chain.position(0)).norm();
                if ((chain.effector() - chain.position(0)).norm() < wanted - goal.tolerance) {
                    unbender_.open(chain, wanted, goal.limits);
                    distance = aimTop(chain, goal.target, goal.limits);
                }
            }
        }
        return {distance, sweeps};
    }

private:
    ChainUnbender unbender_;
};

}  // namespace

}  // namespace marionette::ik

namespace marionette {
std::unique_ptr<IkSolver> makeCcdSolver() { return std::make_unique<ik::CcdSolver>(); }
}  // namespace marionette
