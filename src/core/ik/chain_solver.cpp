#include "core/ik/chain_solver.hpp"

#include <algorithm>
#include <chrono>

namespace marionette::ik {

namespace {
constexpr int kRounds = 16;  // passes over the goals when there are several
}

void ChainSolver::updateWorld(const Skeleton& skeleton, const Pose& pose, AffineList& world, const std::vector<int>& chain) const {
    // The chain's own joints come from the chain's forward kinematics, which has them already;
    // what hangs from them (the effector, side branches) from the pose. The subtree is in
    // depth-first order, so the chain's joints come up in the chain's order.
    const std::vector<int>& order = skeleton.topologicalOrder();
    std::size_t next = 0;
    for (int k = ranges_.position(chain.front()); k < ranges_.end(chain.front()); ++k) {
        const int j = order[k];
        if (next < chain.size() && j == chain[next]) {
            world[j] = chain_.world(static_cast<int>(next++));
            continue;
        }
        world[j] = Affine(world[skeleton.joint(j).parent] * pose.localMatrix(j));
    }
}

const IkReport& ChainSolver::solve(const Skeleton& skeleton, const IkProblem& problem, Pose& pose, AffineList& world) {
    const IkSettings& s = problem.settings;
    const std::size_t goals = problem.goals.size();
    if (!ranges_.isFor(skeleton)) ranges_ = SkeletonRanges(skeleton);
    pinned_.assign(skeleton.size(), 0);
    for (int p : problem.pins) pinned_[p] = 1;
    if (chains_.size() < goals) chains_.resize(goals);
    const int length = chainLimit_ > 0 && (s.chainLength <= 0 || s.chainLength > chainLimit_) ? chainLimit_ : s.chainLength;
    std::size_t longest = 0;
    for (std::size_t g = 0; g < goals; ++g) {
        findChain(skeleton, ranges_, problem.goals[g].effector, length, problem.pins, pinned_, true, chains_[g]);
        longest = std::max(longest, chains_[g].size());
    }
    if (corrections_.size() < longest) corrections_.resize(longest);
    report_.goals.assign(goals, IkGoalReport{});
    report_.iterations = 0;

    ChainGoal goal;
    goal.tolerance = s.tolerance;
    goal.iterations = s.iterations > 0 ? s.iterations : defaultIterations_;
    goal.softness = s.softness;
    goal.limits = problem.limits;
    const int rounds = goals > 1 ? kRounds : 1;
    double lastTotal = 1e300;
    for (int round = 0; round < rounds; ++round) {
        for (std::size_t g = 0; g < goals; ++g) {
            const IkGoal& in = problem.goals[g];
            const std::vector<int>& chain = chains_[g];
            goal.target = toDouble(in.target);
            goal.mayUnbend = true;
            for (std::size_t h = 0; h < goals && !chain.empty(); ++h)
                if (h != g && ranges_.contains(chain.front(), problem.goals[h].effector)) goal.mayUnbend = false;
            goal.pole.reset();
            if (in.pole) goal.pole = toDouble(*in.pole);
            const auto start = std::chrono::steady_clock::now();
            chain_.load(skeleton, pose, world, chain, in.effector);
            const ChainResult r = solveChain(chain_, goal);
            report_.goals[g].iterations += r.iterations;
            if (chain.empty()) continue;
            chain_.corrections(corrections_);
            for (std::size_t k = 0; k < chain.size(); ++k) {
                Quat& q = pose[chain[k]].rotation;
                q = (q * corrections_[k]).normalized();
            }
            updateWorld(skeleton, pose, world, chain);
            report_.goals[g].seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        }
        ++report_.iterations;
        bool all = true;
        double total = 0;
        for (std::size_t g = 0; g < goals; ++g) {
            const IkGoal& in = problem.goals[g];
            IkGoalReport& r = report_.goals[g];
            r.distance = (world[in.effector].translation() - in.target).norm();
            r.reached = r.distance <= s.tolerance;
            all = all && r.reached;
            total += r.distance;
        }
        // Done when every goal is reached, or when a round no longer brings them closer
        // (chains that fight over a joint, or targets out of reach).
        if (all || total >= 0.999 * lastTotal) break;
        lastTotal = total;
    }
    if (goals == 1) report_.iterations = report_.goals[0].iterations;
    report_.seconds = 0;
    for (const IkGoalReport& r : report_.goals) report_.seconds += r.seconds;
    return report_;
}

}  // namespace marionette::ik
