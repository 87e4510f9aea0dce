// FABRIK (Aristidou and Lasenby, 2011): forward and backward reaching on the joints'
// positions, the bones' lengths kept, then each joint, from the top down, turned so that its
// bone points where the positions say, through its limits. Turning rather than placing the
// joints keeps the result a pose (rotations only) and lets the limits act every iteration.
// It stops within the tolerance, or when an iteration no longer brings the effector closer.
// Like CCD it crawls near full extension (each pass gains a small fraction of what is left):
// when a pass gains less than half and the effector is nearer the top than the target is,
// the bends are opened to the target's distance and the top aims (chain_unbend.hpp), which
// without limits lands on the target, and the passes go on from there.
#include <cmath>
#include <vector>

#include "core/ik/chain_solver.hpp"
#include "core/ik/chain_unbend.hpp"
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
        unbender_.reserve(n);
        double reach = 0;
        for (int k = 0; k < n; ++k) reach += length_[k] = chain.boneLength(k);
        const Vec3d base = chain.position(0);
        double distance = (chain.effector() - goal.target).norm();
        if (distance <= goal.tolerance) return {distance, 0};
        if (!goal.limits) return reachFreely(chain, goal, base, reach, distance);
        const double stall = 1e-12 * reach;
        int iterations = 0;
        while (distance > goal.tolerance && iterations < goal.iterations) {
            ++iterations;
            for (int k = 0; k <= n; ++k) points_[k] = chain.position(k);
            reachingPass(goal.target, base, reach);
            // Turn each joint so its bone follows, top down. A turn its limits cut short is
            // tried again from where it stopped: each try gains what the range still allows
            // (a hinge creeps round its axis towards the bone's new direction).
            for (int k = 0; k < n; ++k) {
                if (length_[k] <= 0) continue;
                const Vec3d& p = chain.position(k);
                for (int t = 0; t < 4; ++t) {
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
            if (goal.mayUnbend && distance > goal.tolerance && distance > 0.5 * before) distance = unbend(chain, goal, distance);
        }
        return {distance, iterations};
    }

private:
    // One backward and forward pass on points_ (which hold the chain's positions), or the
    // straight chain towards a target out of reach.
    void reachingPass(const Vec3d& target, const Vec3d& base, double reach) {
        const int n = static_cast<int>(length_.size());
        if ((target - base).norm() >= reach) {
            points_[0] = base;
            for (int k = 0; k < n; ++k) points_[k + 1] = towards(points_[k], target, length_[k]);
            return;
        }
        points_[n] = target;
        for (int k = n - 1; k >= 0; --k) points_[k] = towards(points_[k + 1], points_[k], length_[k]);
        points_[0] = base;
        for (int k = 0; k < n; ++k) points_[k + 1] = towards(points_[k], points_[k + 1], length_[k]);
    }

    // Without limits every turn follows its bone exactly, so the passes can run on the points
    // alone (a few multiplications a joint, no rotations) until the end point is within the
    // tolerance, and the joints turn once at the end: the same result at a fraction of the cost.
    ChainResult reachFreely(ChainPose& chain, const ChainGoal& goal, const Vec3d& base, double reach, double distance) {
        const int n = chain.size();
        for (int k = 0; k <= n; ++k) points_[k] = chain.position(k);
        const double stall = 1e-12 * reach;
        // Half the tolerance on the points: what the turns and the float pose add stays within it.
        const double enough = 0.5 * goal.tolerance;
        double left = distance;
        int iterations = 0;
        while (left > enough && iterations < goal.iterations) {
            ++iterations;
            reachingPass(goal.target, base, reach);
            const double before = left;
            left = (points_[n] - goal.target).norm();
            if (std::abs(before - left) <= stall) break;
            if (goal.mayUnbend && left > enough && left > 0.5 * before) {
                follow(chain);
                left = unbend(chain, goal, left);
                for (int k = 0; k <= n; ++k) points_[k] = chain.position(k);
            }
        }
        follow(chain);
        return {(chain.effector() - goal.target).norm(), iterations};
    }

    // Turns the joints, top down, so that the chain's bones run through points_.
    void follow(ChainPose& chain) {
        for (int k = 0; k < chain.size(); ++k) {
            if (length_[k] <= 0) continue;
            const Vec3d& p = chain.position(k);
            chain.turn(k, shortestArc(chain.position(k + 1) - p, points_[k + 1] - p), nullptr);
            chain.forward(k);
        }
    }

    // A crawling pass: when the chain is too folded for the target's distance, open its bends
    // to it and aim the top. Returns the distance left (`left` when nothing needed opening).
    double unbend(ChainPose& chain, const ChainGoal& goal, double left) {
        const double wanted = (goal.target - chain.position(0)).norm();
        if ((chain.effector() - chain.position(0)).norm() >= wanted - goal.tolerance) return left;
        unbender_.open(chain, wanted, goal.limits);
        return aimTop(chain, goal.target, goal.limits);
    }

    std::vector<double> length_;
    std::vector<Vec3d> points_;
    ChainUnbender unbender_;
};

}  // namespace

}  // namespace marionette::ik

namespace marionette {
std::unique_ptr<IkSolver> makeFabrikSolver() { return std::make_unique<ik::FabrikSolver>(); }
}  // namespace marionette
