// What the one-chain-at-a-time solvers (two-bone, CCD, FABRIK) share: the loop over the
// problem's goals, each solved on its own chain and its corrections applied to the pose
// before the next one; rounds over the goals when there are several (a later chain may
// move an earlier effector). Their chains stop below any joint whose turn would move a
// pinned joint, so pins stay exactly where they are.
#pragma once

#include <optional>
#include <vector>

#include "core/ik/chain_pose.hpp"
#include "core/ik/ik_chain.hpp"
#include "core/ik/ik_solver.hpp"

namespace marionette::ik {

struct ChainGoal {
    Vec3d target;
    std::optional<Vec3d> pole;
    double tolerance = 0;
    int iterations = 1;
    double softness = 0;
    const JointLimits* limits = nullptr;
    // The chain may open its bends in one go (chain_unbend.hpp): it carries no other goal's
    // effector, so the large turns that makes move nothing another chain has reached.
    bool mayUnbend = true;
};

struct ChainResult {
    double distance = 0;
    int iterations = 0;
};

class ChainSolver : public IkSolver {
public:
    // chainLimit: the most joints a chain may have (two-bone: 2), 0: none.
    ChainSolver(int defaultIterations, int chainLimit) : defaultIterations_(defaultIterations), chainLimit_(chainLimit) {}
    const IkReport& solve(const Skeleton& skeleton, const IkProblem& problem, Pose& pose, AffineList& world) final;

protected:
    // Turns `chain` (loaded from the pose) towards goal.target.
    virtual ChainResult solveChain(ChainPose& chain, const ChainGoal& goal) = 0;

private:
    // Brings `world` up to date below the chain's top after its corrections were applied.
    void updateWorld(const Skeleton& skeleton, const Pose& pose, AffineList& world, const std::vector<int>& chain) const;

    int defaultIterations_, chainLimit_;
    SkeletonRanges ranges_;
    std::vector<char> pinned_;
    std::vector<std::vector<int>> chains_;
    std::vector<Quat> corrections_;
    ChainPose chain_;
    IkReport report_;
};

}  // namespace marionette::ik
