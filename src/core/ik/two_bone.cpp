// Two-bone IK: the analytic solve of a top-middle-end chain (shoulder, elbow, wrist; hip,
// knee, ankle). The law of cosines gives the middle joint's angle for the distance to the
// target; the plane the chain bends in is kept (or set by a pole), so the elbow does not
// flip as the target moves. Near full extension an optional soft zone lets the reach
// approach its maximum smoothly instead of snapping straight.
#include "core/ik/two_bone.hpp"

#include <algorithm>
#include <cmath>

#include "core/ik/chain_solver.hpp"
#include "core/ik/joint_limits.hpp"

namespace marionette::ik {

namespace {

// A bone shorter than this (relative to the chain) is treated as absent.
constexpr double kShortBone = 1e-9;

double softened(double d, double reach, double softness) {
    if (softness <= 0) return d;
    const double zone = softness * reach, start = reach - zone;
    if (d <= start) return d;
    return start + zone * (1.0 - std::exp(-(d - start) / zone));
}

// Aims joint k's bone at the target: a chain with one usable bone.
double aim(ChainPose& chain, int k, const Vec3d& target, const JointLimits* limits) {
    chain.turn(k, shortestArc(chain.effector() - chain.position(k), target - chain.position(k)), limits);
    chain.forward(k);
    return (chain.effector() - target).norm();
}

// The unit direction, perpendicular to `along`, in which the middle joint should lie.
Vec3d bendDirection(const Vec3d& bend, const Vec3d& along, bool& ok) {
    const Vec3d perpendicular = bend - bend.dot(along) * along;
    const double n = perpendicular.norm();
    ok = n > 1e-9 * std::max(1.0, bend.norm());
    return ok ? Vec3d(perpendicular / n) : Vec3d::Zero();
}

// Bends the chain in the plane of `along` (unit, from the top towards the target) and `bend`
// (unit, perpendicular to it) so that its end lies `d` from the top towards the target.
double bendTowards(ChainPose& chain, const Vec3d& target, const Vec3d& bend, const Vec3d& along, double d,
                   const JointLimits* limits) {
    const Vec3d a = chain.position(0), b = chain.position(1);
    const double upper = (b - a).norm(), lower = (chain.effector() - b).norm();
    // The law of cosines: the angle at the top between the target's direction and the upper bone.
    const double cosTop = std::clamp((upper * upper + d * d - lower * lower) / (2.0 * upper * d), -1.0, 1.0);
    const double sinTop = std::sqrt(std::max(0.0, 1.0 - cosTop * cosTop));
    const Vec3d middle = a + upper * (cosTop * along + sinTop * bend);
    const Vec3d end = a + d * along;
    chain.turn(0, shortestArc(b - a, middle - a), limits);
    chain.forward(0);
    chain.turn(1, shortestArc(chain.effector() - chain.position(1), end - chain.position(1)), limits);
    chain.forward(1);
    return (chain.effector() - target).norm();
}

}  // namespace

double solveTwoBone(ChainPose& chain, const Vec3d& target, const TwoBoneOptions& options) {
    if (chain.size() == 0) return (chain.effector() - target).norm();
    if (chain.size() == 1) return aim(chain, 0, target, options.limits);
    const Vec3d a = chain.position(0), b = chain.position(1), c = chain.effector();
    const double upper = (b - a).norm(), lower = (c - b).norm();
    const double scale = std::max(upper + lower, 1e-30);
    if (lower < kShortBone * scale) return aim(chain, 0, target, options.limits);
    if (upper < kShortBone * scale) return aim(chain, 1, target, options.limits);

    const Vec3d toTarget = target - a;
    const double distance = toTarget.norm();
    const Vec3d along = distance > 1e-12 * scale ? Vec3d(toTarget / distance) : Vec3d((c - a).normalized());
    const double reach = upper + lower;
    const double d = std::max(std::clamp(softened(distance, reach, options.softness), std::abs(upper - lower), reach),
                              1e-9 * reach);

    // The bend: towards the pole; else the plane the chain bends in now; a straight chain
    // with neither, some perpendicular of the target's direction.
    bool ok = false;
    Vec3d bend = Vec3d::Zero();
    if (options.pole) bend = bendDirection(*options.pole - a, along, ok);
    if (!ok) {
        const Vec3d current = (c - a).normalized();
        bend = bendDirection((b - a) - (b - a).dot(current) * current, along, ok);
    }
    if (!ok) bend = anyPerpendicular(along);
    const Quatd top = chain.localRotation(0), middle = chain.localRotation(1);
    const double left = bendTowards(chain, target, bend, along, d, options.limits);
    const double enough = 1e-9 * reach + (distance - d);
    if (!options.limits || left <= enough) return left;

    // The limits held the chain back: typically a hinged elbow whose axis the plain turn of
    // the shoulder left astray. Search the top's twist about its bone, and then the bend
    // plane's swivel about the target's direction, nearest the preferred plane first.
    const Vec3d end = a + d * along;
    auto tryAt = [&](double swivel, double twist) {
        chain.setLocalRotation(0, top, nullptr);
        chain.setLocalRotation(1, middle, nullptr);
        chain.forward(0);
        bendTowards(chain, target, Eigen::AngleAxisd(swivel, along) * bend, along, d, options.limits);
        if (twist != 0) {
            const Vec3d bone = chain.position(1) - chain.position(0);
            chain.turn(0, Quatd(Eigen::AngleAxisd(twist, bone.normalized())), options.limits);
            chain.forward(0);
            chain.turn(1, shortestArc(chain.effector() - chain.position(1), end - chain.position(1)), options.limits);
            chain.forward(1);
        }
        return (chain.effector() - target).norm();
    };
    constexpr int kSteps = 12;
    constexpr double kStep = 2.0 * 3.14159265358979323846 / kSteps;
    double best = left, bestSwivel = 0, bestTwist = 0;
    for (int s = 0; s < kSteps && best > enough; ++s) {
        const double swivel = ((s + 1) / 2) * (s % 2 ? kStep : -kStep);  // 0, +1, -1, +2, ... steps
        for (int t = 0; t < kSteps; ++t) {
            const double twist = t * kStep - (t > kSteps / 2 ? 2.0 * 3.14159265358979323846 : 0.0);
            const double r = tryAt(swivel, twist);
            if (r < best - 1e-12 * reach) best = r, bestSwivel = swivel, bestTwist = twist;
        }
        // Refine the twist about the best one found on this plane (a golden-section search).
        double lo = bestTwist - kStep, hi = bestTwist + kStep;
        for (int k = 0; k < 30 && best > enough && bestSwivel == swivel; ++k) {
            const double m1 = hi - 0.618033988749895 * (hi - lo), m2 = lo + 0.618033988749895 * (hi - lo);
            const double r1 = tryAt(swivel, m1), r2 = tryAt(swivel, m2);
            if (r1 < r2) hi = m2; else lo = m1;
            const double r = std::min(r1, r2);
            if (r < best) best = r, bestTwist = r1 < r2 ? m1 : m2;
        }
    }
    return tryAt(bestSwivel, bestTwist);
}

namespace {

class TwoBoneSolver final : public ChainSolver {
public:
    TwoBoneSolver() : ChainSolver(1, 2) {}

protected:
    ChainResult solveChain(ChainPose& chain, const ChainGoal& goal) override {
        TwoBoneOptions options;
        if (goal.pole) options.pole = &*goal.pole;
        options.softness = goal.softness;
        options.limits = goal.limits;
        return {solveTwoBone(chain, goal.target, options), 1};
    }
};

}  // namespace

}  // namespace marionette::ik

namespace marionette {
std::unique_ptr<IkSolver> makeTwoBoneSolver() { return std::make_unique<ik::TwoBoneSolver>(); }
}  // namespace marionette
