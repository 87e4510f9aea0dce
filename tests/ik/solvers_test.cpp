// The solvers of the table against the "done when": random reachable targets (made
// by forward kinematics of random poses) reached within the tolerance; unreachable ones
// giving a straight chain towards them; pins that stay; limits never exceeded; an exact
// two-bone solve in its pole plane; continuous poses along a dragged target.
#include <gtest/gtest.h>

#include <cstdlib>
#include <random>

#include "core/builtin/builtin_limits.hpp"
#include "core/ik/ik_chain.hpp"
#include "ik_test_support.hpp"
#include "random_draws.hpp"

namespace marionette {
namespace {

using namespace iktest;

IkReport solveWith(const IkSolverInfo& info, const Skeleton& s, const IkProblem& problem, Pose& pose) {
    AffineList world = worldOf(s, pose);
    const std::unique_ptr<IkSolver> solver = info.make();
    const IkReport report = solver->solve(s, problem, pose, world);
    // The world transforms it kept are the pose's.
    const AffineList fresh = worldOf(s, pose);
    for (int j = 0; j < s.size(); ++j) EXPECT_TRUE(world[j].isApprox(fresh[j], 1e-4f)) << info.id << " joint " << j;
    return report;
}

// An effector with at least `above` ancestors, at random.
int randomEffector(const Skeleton& s, int above, std::mt19937& rng) {
    int deepest = 0;
    for (int j = 0; j < s.size(); ++j) deepest = std::max(deepest, depthOf(s, j));
    std::vector<int> candidates;
    for (int j = 0; j < s.size(); ++j)
        if (depthOf(s, j) >= std::min(above, deepest)) candidates.push_back(j);
    return candidates[std::uniform_int_distribution<std::size_t>(0, candidates.size() - 1)(rng)];
}

TEST(IkSolvers, TheTableHasTheFourSolvers) {
    std::vector<std::string> ids;
    for (const IkSolverInfo& s : ikSolvers()) ids.push_back(s.id);
    EXPECT_EQ(ids, (std::vector<std::string>{"two-bone", "ccd", "fabrik", "dls"}));
    EXPECT_STREQ(defaultIkSolver(2).id, "two-bone");
    EXPECT_STREQ(defaultIkSolver(0).id, "dls");
    EXPECT_STREQ(defaultIkSolver(3).id, "dls");
    EXPECT_EQ(findIkSolver("nope"), nullptr);
}

TEST(IkSolvers, EverySolverReachesRandomReachableTargets) {
    std::mt19937 rng(12);
    for (const NamedSkeleton& model : testSkeletons()) {
        const Skeleton& s = model.skeleton;
        const float tolerance = 1e-4f * skeletonSize(s);
        for (const IkSolverInfo& info : ikSolvers()) {
            for (int trial = 0; trial < 8; ++trial) {
                const int length = info.fixedChain > 0 ? info.fixedChain : std::uniform_int_distribution<int>(0, 5)(rng);
                const int effector = randomEffector(s, std::max(length, 1), rng);
                const Pose start = turned(Pose::rest(s), ancestors(s, effector, 0), rng, 0.5f);
                IkProblem problem;
                problem.settings.chainLength = length;
                problem.settings.tolerance = tolerance;
                problem.goals.push_back({});
                problem.goals[0].effector = effector;
                problem.goals[0].target = positionOf(s, turned(start, ancestors(s, effector, length), rng, 1.2f), effector);
                Pose pose = start;
                const IkReport r = solveWith(info, s, problem, pose);
                const float left = (positionOf(s, pose, effector) - problem.goals[0].target).norm();
                EXPECT_LE(left, tolerance) << info.id << " on " << model.name << ", effector " << effector << ", chain "
                                           << length << ": " << r.iterations << " iterations, target "
                                           << (problem.goals[0].target - positionOf(s, start, ancestors(s, effector, length).front())).norm()
                                           << " from the top";
                EXPECT_TRUE(r.reached()) << info.id << " on " << model.name;
                // Nothing outside the chain moved.
                const std::vector<int> chain = ancestors(s, effector, length);
                for (int j = 0; j < s.size(); ++j)
                    if (std::find(chain.begin(), chain.end(), j) == chain.end()) {
                        EXPECT_TRUE(pose[j].rotation.coeffs() == start[j].rotation.coeffs() &&
                                    pose[j].translation == start[j].translation)
                            << info.id << " moved joint " << j;
                    }
            }
        }
    }
}

TEST(IkSolvers, DampedLeastSquaresReachesFourGoalsAtOnce) {
    std::mt19937 rng(5);
    for (const NamedSkeleton& model : testSkeletons()) {
        const Skeleton& s = model.skeleton;
        if (s.size() < 10) continue;
        // The four deepest leaves: hands and feet on a human.
        std::vector<int> leaves;
        for (int j = 0; j < s.size(); ++j)
            if (s.children(j).empty()) leaves.push_back(j);
        std::sort(leaves.begin(), leaves.end(), [&](int a, int b) { return depthOf(s, a) > depthOf(s, b); });
        leaves.resize(4);
        for (int trial = 0; trial < 4; ++trial) {
            std::vector<int> all(s.size());
            std::iota(all.begin(), all.end(), 0);
            const Pose goal = turned(Pose::rest(s), all, rng, 0.6f);
            IkProblem problem;
            problem.settings.tolerance = 1e-4f * skeletonSize(s);
            for (int leaf : leaves) {
                IkGoal g;
                g.effector = leaf;
                g.target = positionOf(s, goal, leaf);
                problem.goals.push_back(g);
            }
            Pose pose = Pose::rest(s);
            const IkReport r = solveWith(*findIkSolver("dls"), s, problem, pose);
            for (std::size_t k = 0; k < leaves.size(); ++k)
                EXPECT_LE((positionOf(s, pose, leaves[k]) - problem.goals[k].target).norm(), problem.settings.tolerance)
                    << model.name << " leaf " << leaves[k] << " after " << r.iterations << " iterations";
        }
    }
}

TEST(IkSolvers, DampedLeastSquaresReachesAnOrientationToo) {
    std::mt19937 rng(8);
    const Skeleton s = makeBuiltinCharacter("humanoid")->skeleton;
    const int hand = s.find("l_wrist");
    const Pose goal = turned(Pose::rest(s), ancestors(s, hand, 0), rng, 0.5f);
    IkProblem problem;
    problem.settings.tolerance = 1e-4f * skeletonSize(s);
    IkGoal g;
    g.effector = hand;
    g.target = positionOf(s, goal, hand);
    g.orientation = Quat(worldOf(s, goal)[hand].linear());
    problem.goals.push_back(g);
    Pose pose = Pose::rest(s);
    solveWith(*findIkSolver("dls"), s, problem, pose);
    const Affine at = worldOf(s, pose)[hand];
    EXPECT_LE((at.translation() - g.target).norm(), problem.settings.tolerance);
    EXPECT_LT(Quat(at.linear()).angularDistance(*g.orientation), 1e-3f);
}

// The chain points from its top straight at the target, its effector one reach away.
void expectStraightTowards(const Skeleton& s, const Pose& pose, const std::vector<int>& chain, int effector,
                           const Vec3& target, const std::string& what) {
    const AffineList w = worldOf(s, pose);
    const Vec3 top = w[chain.front()].translation();
    const Vec3 dir = (target - top).normalized();
    float reach = 0;
    std::vector<int> joints = chain;
    joints.push_back(effector);
    for (std::size_t k = 1; k < joints.size(); ++k) reach += s.joint(joints[k]).rest.translation.norm();
    float along = 0;
    for (std::size_t k = 1; k < joints.size(); ++k) {
        along += s.joint(joints[k]).rest.translation.norm();
        const Vec3 expected = top + along * dir;
        EXPECT_LT((w[joints[k]].translation() - expected).norm(), 2e-3f * reach) << what << ", joint " << joints[k];
    }
}

TEST(IkSolvers, CcdAndFabrikReachTargetsNearFullExtensionInAFewSweeps) {
    // Where aiming alone crawls (hundreds of sweeps on average before the chain_unbend step):
    // targets at 97 % to 99.5 % of a 5-joint chain's reach, in every direction, from a bent start.
    std::mt19937 rng(11);
    for (int trial = 0; trial < 4; ++trial) {
        const Skeleton s = randomChain(6, rng);
        const float reach = chainReach(s);
        const Pose start = turned(Pose::rest(s), {0, 1, 2, 3, 4}, rng, 0.8f);
        std::uniform_real_distribution<float> fraction(0.97f, 0.995f);
        for (const char* id : {"ccd", "fabrik"}) {
            long sweeps = 0;
            const int targets = 24;
            std::mt19937 pick(trial);
            for (int k = 0; k < targets; ++k) {
                IkProblem problem = tipProblem(s);
                problem.goals[0].target = fraction(pick) * reach * randomTurn(pick, 3.14f).toRotationMatrix().col(0);
                Pose pose = start;
                const IkReport r = solveWith(*findIkSolver(id), s, problem, pose);
                EXPECT_TRUE(r.reached()) << id << " trial " << trial << " target " << k << ": " << r.goals[0].distance;
                EXPECT_LE(r.iterations, 40) << id << " trial " << trial << " target " << k;
                sweeps += r.iterations;
            }
            EXPECT_LE(double(sweeps) / targets, 8.0) << id << " trial " << trial << ": sweeps on average";
        }
    }
}

TEST(IkSolvers, UnreachableTargetsGetAStraightChainTowardsThem) {
    std::mt19937 rng(3);
    for (int trial = 0; trial < 6; ++trial) {
        const Skeleton s = randomChain(5, rng);
        for (const IkSolverInfo& info : ikSolvers()) {
            const int length = info.fixedChain > 0 ? info.fixedChain : 4;
            const int effector = 4;
            const std::vector<int> chain = ancestors(s, effector, length);
            const Pose start = turned(Pose::rest(s), chain, rng, 0.8f);
            float reach = 0;
            for (int k = 5 - length; k < 5; ++k) reach += s.joint(k).rest.translation.norm();
            const Vec3 top = positionOf(s, start, chain.front());
            IkProblem problem;
            problem.settings.chainLength = length;
            problem.settings.tolerance = 1e-4f * skeletonSize(s);
            problem.goals.push_back({});
            problem.goals[0].effector = effector;
            problem.goals[0].target = top + 1.6f * reach * randomTurn(rng, 3.14f).toRotationMatrix().col(0);
            Pose pose = start;
            const IkReport r = solveWith(info, s, problem, pose);
            EXPECT_FALSE(r.reached()) << info.id;
            expectStraightTowards(s, pose, chain, effector, problem.goals[0].target,
                                  std::string(info.id) + " trial " + std::to_string(trial));
        }
    }
}

TEST(IkSolvers, PinnedFeetStayWhileAHandIsDragged) {
    const Skeleton s = makeBuiltinCharacter("humanoid")->skeleton;
    const int hand = s.find("r_hand_end"), left = s.find("l_ankle"), right = s.find("r_ankle");
    std::mt19937 rng(21);
    for (const IkSolverInfo& info : ikSolvers()) {
        for (int trial = 0; trial < 5; ++trial) {
            IkProblem problem;
            problem.pins = {left, right};
            problem.settings.tolerance = 1e-4f * skeletonSize(s);
            IkGoal g;
            g.effector = hand;
            // Somewhere the arm and spine can reach, and a place too low to reach at all.
            const Pose goal = turned(Pose::rest(s), {s.find("spine"), s.find("chest"), s.find("r_shoulder"),
                                                     s.find("r_elbow"), s.find("r_wrist")}, rng, 0.7f);
            g.target = trial < 4 ? positionOf(s, goal, hand) : Vec3(-0.6f, -0.5f, 0.4f);
            problem.goals.push_back(g);
            const Pose start = Pose::rest(s);
            Pose pose = start;
            solveWith(info, s, problem, pose);
            for (int p : problem.pins)
                EXPECT_LT((positionOf(s, pose, p) - positionOf(s, start, p)).norm(), 1e-5f)
                    << info.id << " moved pin " << s.joint(p).name << " (trial " << trial << ")";
        }
    }
}

TEST(IkSolvers, DampedLeastSquaresHoldsPinnedFeetWithTheLegs) {
    // The chain runs to the root, whose turns would carry the feet: the legs hold them.
    const Skeleton s = makeBuiltinCharacter("humanoid")->skeleton;
    const int hand = s.find("r_hand_end"), left = s.find("l_ankle"), right = s.find("r_ankle");
    const Pose start = Pose::rest(s);
    IkProblem problem;
    problem.pins = {left, right};
    problem.settings.tolerance = 1e-4f * skeletonSize(s);
    IkGoal g;
    g.effector = hand;
    g.target = Vec3(-0.55f, 0.9f, 0.35f);  // low and in front: the body must lean
    problem.goals.push_back(g);
    Pose pose = start;
    const IkReport r = solveWith(*findIkSolver("dls"), s, problem, pose);
    EXPECT_TRUE(r.reached()) << r.goals[0].distance;
    for (int p : problem.pins) EXPECT_LT((positionOf(s, pose, p) - positionOf(s, start, p)).norm(), 1e-5f);
    // A pinned foot also keeps its orientation (it stays flat).
    for (int p : problem.pins)
        EXPECT_LT(Quat(worldOf(s, pose)[p].linear()).angularDistance(Quat(worldOf(s, start)[p].linear())), 1e-4f);
    // And the pelvis did turn: the legs had work to do.
    EXPECT_GT(pose[s.root()].rotation.angularDistance(start[s.root()].rotation), 0.01f);
}

TEST(IkSolvers, PinsHoldWithinTheLimitsToo) {
    // The built-in human's knees rest straight, at the end of their range: the legs hold the
    // feet by the hips alone then, and the hand still gets there.
    const CharacterPtr c = makeBuiltinCharacter("humanoid");
    const Skeleton& s = c->skeleton;
    const JointLimits limits = *builtinLimits(*c);
    const Pose start = Pose::rest(s);
    for (const Vec3& target : {Vec3(0.4f, 1.0f, 0.4f), Vec3(-0.55f, 0.9f, 0.35f), Vec3(0.1f, 1.1f, 0.5f)}) {
        IkProblem problem;
        problem.limits = &limits;
        problem.pins = {s.find("l_ankle"), s.find("r_ankle")};
        problem.settings.tolerance = 1e-4f * skeletonSize(s);
        IkGoal g;
        g.effector = target.x() > 0 ? s.find("l_hand_end") : s.find("r_hand_end");
        g.target = target;
        problem.goals.push_back(g);
        Pose pose = start;
        const IkReport r = solveWith(*findIkSolver("dls"), s, problem, pose);
        EXPECT_TRUE(r.reached()) << target.transpose() << ": " << r.goals[0].distance;
        for (int p : problem.pins) EXPECT_LT((positionOf(s, pose, p) - positionOf(s, start, p)).norm(), 1e-5f);
        for (int j = 0; j < s.size(); ++j) EXPECT_LT(limits.excessDegrees(j, pose[j].rotation), 1e-2) << s.joint(j).name;
    }
}

TEST(IkSolvers, TheHipsDropWithTheFeetPinned) {
    const Skeleton s = makeBuiltinCharacter("humanoid")->skeleton;
    const int pelvis = s.find("pelvis");
    const Pose start = Pose::rest(s);
    IkProblem problem;
    problem.pins = {s.find("l_ankle"), s.find("r_ankle")};
    problem.settings.tolerance = 1e-4f * skeletonSize(s);
    IkGoal g;
    g.effector = pelvis;
    g.target = positionOf(s, start, pelvis) + Vec3(0.05f, -0.2f, 0.0f);
    problem.goals.push_back(g);
    Pose pose = start;
    const IkReport r = solveWith(*findIkSolver("dls"), s, problem, pose);
    EXPECT_TRUE(r.reached()) << r.goals[0].distance;
    for (int p : problem.pins) EXPECT_LT((positionOf(s, pose, p) - positionOf(s, start, p)).norm(), 1e-5f);
}

TEST(IkSolvers, LimitsAreNeverExceeded) {
    std::mt19937 rng(17);
    for (const std::string name : {"humanoid", "dog", "lamp"}) {
        const CharacterPtr c = makeBuiltinCharacter(name);
        const Skeleton& s = c->skeleton;
        const JointLimits limits = *builtinLimits(*c);
        std::vector<int> all(s.size());
        std::iota(all.begin(), all.end(), 0);
        for (const IkSolverInfo& info : ikSolvers()) {
            for (int trial = 0; trial < 10; ++trial) {
                const int length = info.fixedChain > 0 ? info.fixedChain : std::uniform_int_distribution<int>(0, 4)(rng);
                const int effector = randomEffector(s, std::max(length, 1), rng);
                IkProblem problem;
                problem.limits = &limits;
                problem.settings.chainLength = length;
                problem.settings.tolerance = 1e-4f * skeletonSize(s);
                problem.goals.push_back({});
                problem.goals[0].effector = effector;
                // Half of them far out of range of any pose: the solvers push hard at the limits.
                const Pose goal = turned(Pose::rest(s), all, rng, trial % 2 ? 3.0f : 1.0f, trial % 2 ? nullptr : &limits);
                problem.goals[0].target = positionOf(s, goal, effector) * (trial % 2 ? 2.0f : 1.0f);
                Pose pose = Pose::rest(s);
                solveWith(info, s, problem, pose);
                for (int j = 0; j < s.size(); ++j)
                    EXPECT_LT(limits.excessDegrees(j, pose[j].rotation), 1e-2)
                        << info.id << " on " << name << ": " << s.joint(j).name << " out of its range";
            }
        }
    }
}

TEST(IkSolvers, LimitedRandomChainsStayInRange) {
    std::mt19937 rng(23);
    for (int trial = 0; trial < 6; ++trial) {
        const Skeleton s = randomChain(6, rng);
        JointLimits limits(s);
        std::uniform_real_distribution<float> half(5.0f, 60.0f);
        for (int j = 0; j < s.size(); ++j) {
            if (j % 2) {
                const Vec3 low = -drawVec3(half, rng);
                limits.set(j, JointLimit::euler(low, drawVec3(half, rng)));
            } else {
                const float cone = half(rng), twistLow = -half(rng), twistHigh = half(rng);
                limits.set(j, JointLimit::swingTwist(cone, twistLow, twistHigh));
            }
        }
        for (const IkSolverInfo& info : ikSolvers()) {
            IkProblem problem;
            problem.limits = &limits;
            problem.settings.chainLength = info.fixedChain;
            problem.goals.push_back({});
            problem.goals[0].effector = 5;
            problem.goals[0].target = Vec3(2.0f, -1.0f, 0.5f);
            Pose pose = Pose::rest(s);
            solveWith(info, s, problem, pose);
            for (int j = 0; j < s.size(); ++j) EXPECT_LT(limits.excessDegrees(j, pose[j].rotation), 1e-2) << info.id << " " << j;
        }
    }
}

TEST(TwoBone, IsExactAndBendsInThePolePlane) {
    std::mt19937 rng(31);
    const IkSolverInfo& twoBone = *findIkSolver("two-bone");
    for (int trial = 0; trial < 200; ++trial) {
        const Skeleton s = randomChain(3, rng);
        const Pose start = turned(Pose::rest(s), {0, 1}, rng, 1.0f);
        const AffineList w = worldOf(s, start);
        const Vec3 a = w[0].translation();
        const float upper = s.joint(1).rest.translation.norm(), lower = s.joint(2).rest.translation.norm();
        std::uniform_real_distribution<float> u(0.0f, 1.0f);
        const float lo = std::abs(upper - lower) + 0.01f * (upper + lower), hi = 0.99f * (upper + lower);
        const Vec3 target = a + (lo + u(rng) * (hi - lo)) * randomTurn(rng, 3.14f).toRotationMatrix().col(0);
        const Vec3 pole = a + randomTurn(rng, 3.14f).toRotationMatrix().col(1);
        IkProblem problem;
        problem.goals.push_back({});
        problem.goals[0].effector = 2;
        problem.goals[0].target = target;
        problem.goals[0].pole = pole;
        problem.settings.tolerance = 1e-7f;
        Pose pose = start;
        solveWith(twoBone, s, problem, pose);
        const AffineList after = worldOf(s, pose);
        EXPECT_LT((after[2].translation() - target).norm(), 2e-5f * (upper + lower)) << trial;
        // The middle joint lies in the plane of the top, the target and the pole, on the pole's side.
        const Vec3 along = (target - a).normalized();
        Vec3 towardsPole = (pole - a) - (pole - a).dot(along) * along;
        if (towardsPole.norm() < 1e-3f) continue;
        towardsPole.normalize();
        const Vec3 normal = along.cross(towardsPole);
        const Vec3 middle = after[1].translation() - a;
        EXPECT_LT(std::abs(middle.dot(normal)), 1e-4f * upper) << trial;
        EXPECT_GE(middle.dot(towardsPole), -1e-5f * upper) << trial;
    }
}

TEST(TwoBone, WithoutAPoleKeepsThePlaneItBendsIn) {
    std::mt19937 rng(37);
    for (int trial = 0; trial < 50; ++trial) {
        const Skeleton s = randomChain(3, rng);
        const Pose start = turned(Pose::rest(s), {0, 1}, rng, 1.0f);
        const AffineList w = worldOf(s, start);
        const Vec3 a = w[0].translation(), b = w[1].translation(), c = w[2].translation();
        const Vec3 normal = (b - a).cross(c - a).normalized();
        // A target in the same plane, turned and nearer or farther (but not so near full
        // extension or so folded that the bend's plane is hard to tell).
        const float upper = (b - a).norm(), lower = (c - b).norm();
        const float lo = std::abs(upper - lower) + 0.1f * (upper + lower), hi = 0.9f * (upper + lower);
        if (lo >= hi) continue;
        const float distance = std::uniform_real_distribution<float>(lo, hi)(rng);
        const Vec3 target = a + distance * (Eigen::AngleAxisf(0.4f, normal) * (c - a)).normalized();
        IkProblem problem;
        problem.goals.push_back({});
        problem.goals[0].effector = 2;
        problem.goals[0].target = target;
        Pose pose = start;
        solveWith(*findIkSolver("two-bone"), s, problem, pose);
        const AffineList after = worldOf(s, pose);
        const Vec3 a2 = after[0].translation(), b2 = after[1].translation(), c2 = after[2].translation();
        EXPECT_GT((b2 - a2).cross(c2 - a2).normalized().dot(normal), 0.999f) << trial;
    }
}

TEST(TwoBone, SoftnessApproachesFullExtensionWithoutASnap) {
    // The middle joint's angle against the target's distance: with a soft zone its steps
    // stay bounded through full extension; exact, they grow like 1/sqrt(step) there.
    std::vector<Joint> joints(3);
    joints[1].parent = 0;
    joints[1].rest.translation = Vec3(1, 0, 0);
    joints[2].parent = 1;
    joints[2].rest.translation = Vec3(1, 0, 0);
    const Skeleton s = Skeleton::fromJoints(joints);
    Pose bent = Pose::rest(s);
    bent[1].rotation = Quat(Eigen::AngleAxisf(0.5f, Vec3::UnitZ()));
    auto largestStep = [&](float softness) {
        float most = 0, previous = -1;
        const float step = 1e-4f;
        for (float d = 1.7f; d < 2.2f; d += step) {
            IkProblem problem;
            problem.goals.push_back({});
            problem.goals[0].effector = 2;
            problem.goals[0].target = Vec3(d, 0, 0);
            problem.settings.softness = softness;
            Pose pose = bent;
            solveWith(*findIkSolver("two-bone"), s, problem, pose);
            const float angle = pose[1].rotation.angularDistance(Quat::Identity());
            if (previous >= 0) most = std::max(most, std::abs(angle - previous) / step);
            previous = angle;
        }
        return most;
    };
    const float soft = largestStep(0.1f), hard = largestStep(0.0f);
    EXPECT_LT(soft, 5.0f) << "radians per unit of target distance";
    EXPECT_GT(hard, 4.0f * soft) << "exact: the snap the soft zone removes";
}

TEST(IkSolvers, ADraggedTargetChangesThePoseContinuously) {
    // The viewer's drag: each frame solves from the last frame's pose for a target a small
    // step further along a path. No step of the pose may be larger than a bound made from
    // the target's step: a flip of the elbow is a turn of about pi.
    const Skeleton s = makeBuiltinCharacter("humanoid")->skeleton;
    const int hand = s.find("l_wrist");
    const float arm = 0.55f;
    for (const IkSolverInfo& info : ikSolvers()) {
        IkProblem problem;
        problem.settings.chainLength = info.fixedChain > 0 ? 2 : 4;
        problem.settings.tolerance = 1e-4f * skeletonSize(s);
        problem.goals.push_back({});
        problem.goals[0].effector = hand;
        Pose pose = Pose::rest(s);
        const Vec3 shoulder = positionOf(s, pose, s.find("l_shoulder"));
        const int steps = 400;
        const float radius = 0.12f;
        const float step = 2 * 3.14159265f * radius / steps;
        float worst = 0;
        for (int k = 0; k <= steps; ++k) {
            const float angle = 2 * 3.14159265f * k / steps;
            // A circle in front of the shoulder, within reach.
            problem.goals[0].target = shoulder + Vec3(0.25f, radius * std::cos(angle), 0.15f + radius * std::sin(angle));
            Pose before = pose;
            solveWith(info, s, problem, pose);
            if (k > 0) worst = std::max(worst, largestTurn(before, pose));
        }
        EXPECT_LT(worst, 5.0f * step / arm) << info.id << ": a step of " << worst << " rad for a target step of " << step;
    }
}

TEST(IkSolvers, ADragNearFullExtensionStaysContinuousForCcdAndFabrik) {
    // Where CCD and FABRIK open the chain's bends in one go (chain_unbend.hpp): a target
    // circling the top at 98 % of the reach, each frame from the last frame's pose. Opening
    // the bends by what one frame's step needs must be a small turn, not a jump.
    std::mt19937 rng(21);
    std::srand(21);  // randomChain's rest rotations come from Eigen's UnitRandom (std::rand)
    const Skeleton s = randomChain(6, rng);
    const float reach = chainReach(s);
    for (const char* id : {"ccd", "fabrik"}) {
        IkProblem problem = tipProblem(s);
        Pose pose = Pose::rest(s);
        const int steps = 400;
        const float radius = 0.98f * reach, step = 2 * 3.14159265f * radius / steps;
        float worst = 0;
        for (int k = 0; k <= steps; ++k) {
            const float angle = 2 * 3.14159265f * k / steps;
            problem.goals[0].target = radius * Vec3(std::cos(angle), 0.3f * std::sin(angle), std::sin(angle)).normalized();
            const Pose before = pose;
            const IkReport r = solveWith(*findIkSolver(id), s, problem, pose);
            EXPECT_TRUE(r.reached()) << id << " step " << k;
            if (k > 0) worst = std::max(worst, largestTurn(before, pose));
        }
        // Near full extension a step of the target asks more of the bends than within reach
        // (the chain is nearly singular): 10 times the step over the reach, where a flip is a
        // turn of about pi.
        EXPECT_LT(worst, 10.0f * step / reach) << id << ": a step of " << worst << " rad for a target step of " << step;
    }
}

TEST(IkSolvers, ADraggedTargetChangesThePoseContinuouslyWithinTheLimits) {
    // The same drag with the built-in human's limits, as the viewer's IK tool solves it
    // (damped least squares, the wrist with its elbow, shoulder and chest): where the arm
    // runs along its limits no joint may flip from one side of its range to another.
    const CharacterPtr c = makeBuiltinCharacter("humanoid");
    const Skeleton& s = c->skeleton;
    const JointLimits limits = *builtinLimits(*c);
    const int hand = s.find("l_wrist");
    const float arm = 0.55f;
    IkProblem problem;
    problem.limits = &limits;
    problem.settings.chainLength = 3;
    problem.settings.tolerance = 1e-4f * skeletonSize(s);
    problem.goals.push_back({});
    problem.goals[0].effector = hand;
    Pose pose = Pose::rest(s);
    const Vec3 shoulder = positionOf(s, pose, s.find("l_shoulder"));
    const int steps = 400;
    float worst = 0, step = 0;
    for (const float radius : {0.12f, 0.3f}) {
        step = std::max(step, 2 * 3.14159265f * radius / steps);
        for (int k = 0; k <= steps; ++k) {
            const float angle = 2 * 3.14159265f * k / steps;
            // Circles in front of the shoulder and across the body, some of them out of reach.
            problem.goals[0].target = shoulder + Vec3(0.1f + radius * std::cos(angle), -0.2f + radius * std::sin(angle), 0.3f);
            Pose before = pose;
            solveWith(*findIkSolver("dls"), s, problem, pose);
            if (k > 0) worst = std::max(worst, largestTurn(before, pose));
            for (int j = 0; j < s.size(); ++j) ASSERT_LT(limits.excessDegrees(j, pose[j].rotation), 1e-2) << s.joint(j).name;
        }
    }
    // Solved in the joints' Euler angles it turns about 1.6 times the target's step over the
    // arm; clamped back into the ranges after each free turn, over 5 times.
    EXPECT_LT(worst, 2.5f * step / arm) << "a step of " << worst << " rad for a target step of " << step;
}

TEST(IkChains, RunUpToTheLengthTheRootOrTheFirstPin) {
    const Skeleton s = makeBuiltinCharacter("humanoid")->skeleton;
    const SkeletonRanges ranges(s);
    std::vector<char> pinned(s.size(), 0);
    std::vector<int> chain;
    auto names = [&] {
        std::vector<std::string> n;
        for (int j : chain) n.push_back(s.joint(j).name);
        return n;
    };
    const int hand = s.find("l_hand_end");
    findChain(s, ranges, hand, 2, {}, pinned, false, chain);
    EXPECT_EQ(names(), (std::vector<std::string>{"l_elbow", "l_wrist"}));
    findChain(s, ranges, hand, 0, {}, pinned, false, chain);
    EXPECT_EQ(names(), (std::vector<std::string>{"pelvis", "spine", "chest", "l_shoulder", "l_elbow", "l_wrist"}));
    const std::vector<int> pins = {s.find("chest")};
    pinned[pins[0]] = 1;
    findChain(s, ranges, hand, 0, pins, pinned, false, chain);
    EXPECT_EQ(names(), (std::vector<std::string>{"chest", "l_shoulder", "l_elbow", "l_wrist"})) << "the pin turns in place";
    pinned.assign(s.size(), 0);
    const std::vector<int> foot = {s.find("r_ankle")};
    pinned[foot[0]] = 1;
    findChain(s, ranges, hand, 0, foot, pinned, true, chain);
    EXPECT_EQ(names(), (std::vector<std::string>{"spine", "chest", "l_shoulder", "l_elbow", "l_wrist"}))
        << "the pelvis would carry the pinned foot away";
    findChain(s, ranges, hand, 0, foot, pinned, false, chain);
    EXPECT_EQ(chain.front(), s.root()) << "damped least squares holds the foot with the leg instead";
}

}  // namespace
}  // namespace marionette
