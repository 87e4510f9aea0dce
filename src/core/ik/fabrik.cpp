// FABRIK (Aristidou and Lasenby, 2011): forward and backward reaching on the joints'
// positions, the bones' lengths kept, then each joint, from the top down, turned so that its
// bone points where the positions say, through its limits. Turning rather than placing the
// joints keeps the result a pose (rotations only) and lets the limits act every iteration.
// It stops within the tolerance, or when an iteration no longer brings the effector closer.
// Like CCD it converges slowly near full extension, hence the default of iterations.
#include <cmath>
#include <vector>

#include "core/ik/chain_solver.hpp"
#include "core/ik/joint_limits.hpp"

namespace marionette::ik {

namespace {

// The point `length` from `from` towards `to` (`from` itself when they coincide).
Vec3d towards(const Vec3d& from, const Vec3d& to, double length) {
    const Vec3d d = to - from;
    const double n = d.norm();
    return n > 0 ? Vec3d(from + (length / n) * d) : from;
}

class FabrikSolver final : public ChainSolver {
public:
    FabrikSolver() : ChainSolver(findIkSolver("fabrik")->defaultIterations, 0) {}

protected:
    ChainResult solveChain(ChainPose& chain, const ChainGoal& goal) override {
        const int n = chain.size();
        if (n == 0) return {(chain.effector() - goal.target).norm(), 0};
        length_.resize(n);
        points_.resize(n + 1);
        double reach = 0;
        for (int k = 0; k < n; ++k) reach += length_[k] = chain.boneLength(k);
        const Vec3d base = chain.position(0);
        double distance = (chain.effector() - goal.target).norm();
        const double stall = 1e-12 * reach;
        int iterations = 0;
        while (distance > goal.tolerance && iterations < goal.iterations) {
            ++iterations;
            if ((goal.target - base).norm() >= reach) {
                // Out of reach: the chain straight towards the target.
                points_[0] = base;
                for (int k = 0; k < n; ++k) points_[k + 1] = towards(points_[k], goal.target, length_[k]);
            } else {
                for (int k = 0; k <= n; ++k) points_[k] = chain.position(k);
                points_[n] = goal.target;
                for (int k = n - 1; k >= 0; --k) points_[k] = towards(points_[k + 1], points_[k], length_[k]);
                points_[0] = base;
                for (int k = 0; k < n; ++k) points_[k + 1] = towards(points_[k], points_[k + 1], length_[k]);
            }
            // Turn each joint so its bone follows, top down. A turn its limits cut short is
            // tried again from where it stopped: each try gains what the range still allows
            // (a hinge creeps round its axis towards the bone's new direction).
            const int tries = goal.limits ? 4 : 1;
            for (int k = 0; k < n; ++k) {
                if (length_[k] <= 0) continue;
                const Vec3d& p = chain.position(k);
                for (int t = 0; t < tries; ++t) {
                    const Quatd wanted = shortestArc(chain.position(k + 1) - p, points_[k + 1] - p);
                    const Quatd turned = chain.turn(k, wanted, goal.limits);
                    chain.forward(k);
                    if (std::abs(turned.dot(wanted)) > 1.0 - 1e-12) break;  // not cut short
                }
            }
            const double before = distance;
            distance = (chain.effector() - goal.target).norm();
            // No closer: out of reach (now straight), or held by the limits.
            if (std::abs(before - distance) <= stall) break;
        }
        return {distance, iterations};
    }

private:
    std::vector<double> length_;
    std::vector<Vec3d> points_;
};

}  // namespace

}  // namespace marionette::ik

namespace marionette {
std::unique_ptr<IkSolver> makeFabrikSolver() { return std::make_unique<ik::FabrikSolver>(); }
}  // namespace marionette
