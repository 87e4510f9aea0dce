// The IK solvers and picking, one core. Each solve starts from the same pose towards a
// target from a fixed list of random reachable ones (forward kinematics of random poses of
// the chain), cycling through the list; the counters give the mean iterations a solve
// took and the share of targets reached, so the solvers compare on the same targets.
// Baselines in the same run: one forward kinematics pass of the skeleton (what any solver
// must at least do to see its result) and a ray tested against every triangle.
//   bench_ik --benchmark_filter='two_bone|fk'       the two-bone item with its baseline
#include <benchmark/benchmark.h>

#include <limits>
#include <memory>
#include <random>

#include "core/builtin/builtin_characters.hpp"
#include "core/ik/chain_pose.hpp"
#include "core/ik/ik_solver.hpp"
#include "core/ik/two_bone.hpp"
#include "core/io/asset_spec.hpp"
#include "core/pose/forward_kinematics.hpp"
#include "core/scene/picking.hpp"

using namespace marionette;

namespace {

constexpr int kTargets = 256;

CharacterPtr courseModel(int n) {
    static CharacterPtr models[5];
    if (!models[n])
        models[n] = loadCharacter(AssetSpec::fromArgument(std::string(MARIONETTE_COURSE_DATA) + "/Model" + std::to_string(n)));
    return models[n];
}

const Skeleton& humanoid() {
    static const CharacterPtr c = makeBuiltinCharacter("humanoid");
    return c->skeleton;
}

Quat randomTurn(std::mt19937& rng, float maxAngle) {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    Vec3 axis(u(rng), u(rng), u(rng));
    if (axis.norm() < 1e-3f) axis = Vec3::UnitX();
    return Quat(Eigen::AngleAxisf(maxAngle * std::abs(u(rng)), axis.normalized()));
}

// A chain of `joints` turning joints and an effector, bones of random length and direction,
// random rest rotations: the "5-joint chain" of the issue.
Skeleton randomChain(int joints, std::mt19937& rng) {
    std::uniform_real_distribution<float> length(0.2f, 1.0f), coord(-1.0f, 1.0f);
    std::vector<Joint> list(joints + 1);
    for (int j = 0; j <= joints; ++j) {
        list[j].parent = j - 1;
        if (j > 0) list[j].rest.translation = length(rng) * Vec3(coord(rng), coord(rng), coord(rng)).normalized();
        list[j].rest.rotation = Quat::UnitRandom();
    }
    return Skeleton::fromJoints(list);
}

// Random reachable targets for `effectors`: each one where a random pose of `turning` puts it.
std::vector<std::vector<Vec3>> reachableTargets(const Skeleton& s, const std::vector<int>& turning,
                                                const std::vector<int>& effectors, unsigned seed) {
    std::mt19937 rng(seed);
    std::vector<std::vector<Vec3>> out;
    AffineList w;
    for (int k = 0; k < kTargets; ++k) {
        Pose p = Pose::rest(s);
        for (int j : turning) p[j].rotation = (p[j].rotation * randomTurn(rng, 1.2f)).normalized();
        forwardKinematics(s, p, w);
        std::vector<Vec3> t;
        for (int e : effectors) t.push_back(w[e].translation());
        out.push_back(t);
    }
    return out;
}

// fromStart: each solve from the same starting pose (its pose and world copied back before
// it, which the timing includes); else each from the last one's result, as the viewer's drag
// solves (what an analytic solver's cost alone is measured with).
void solveAll(benchmark::State& state, const Skeleton& s, IkProblem problem, const IkSolverInfo& info,
              const std::vector<std::vector<Vec3>>& targets, bool fromStart = true) {
    const std::unique_ptr<IkSolver> solver = info.make();
    const Pose start = Pose::rest(s);
    AffineList startWorld;
    forwardKinematics(s, start, startWorld);
    Pose pose = start;
    AffineList world = startWorld;
    long solves = 0, iterations = 0, reached = 0;
    std::size_t next = 0;
    for (auto _ : state) {
        const std::vector<Vec3>& t = targets[next];
        next = (next + 1) % targets.size();
        for (std::size_t g = 0; g < problem.goals.size(); ++g) problem.goals[g].target = t[g];
        if (fromStart) {
            pose.local = start.local;  // copies into the same storage: no allocation
            world = startWorld;
        }
        const IkReport& r = solver->solve(s, problem, pose, world);
        benchmark::DoNotOptimize(pose.local.data());
        ++solves;
        iterations += r.iterations;
        reached += r.reached();
    }
    state.counters["iterations"] = double(iterations) / double(std::max(solves, 1L));
    state.counters["reached"] = double(reached) / double(std::max(solves, 1L));
}

// Baseline: forward kinematics of a whole skeleton (the humanoid's 22 joints, the course's 18).
void fk(benchmark::State& state, int model) {
    const Skeleton& s = model == 0 ? humanoid() : courseModel(model)->skeleton;
    const Pose pose = Pose::rest(s);
    AffineList world;
    forwardKinematics(s, pose, world);
    for (auto _ : state) {
        forwardKinematics(s, pose, world, s.root());
        benchmark::DoNotOptimize(world.data());
    }
}

// The two-bone kernel alone, on the humanoid's left arm: load the chain, solve, corrections.
void twoBoneKernel(benchmark::State& state) {
    const Skeleton& s = humanoid();
    const int wrist = s.find("l_wrist"), elbow = s.find("l_elbow"), shoulder = s.find("l_shoulder");
    const auto targets = reachableTargets(s, {shoulder, elbow}, {wrist}, 1);
    const Pose pose = Pose::rest(s);
    AffineList world;
    forwardKinematics(s, pose, world);
    const int chain[2] = {shoulder, elbow};
    ik::ChainPose c;
    Quat corrections[2];
    std::size_t next = 0;
    long reached = 0, solves = 0;
    for (auto _ : state) {
        c.load(s, pose, world, chain, wrist);
        const double left = ik::solveTwoBone(c, targets[next][0].cast<double>(), {});
        c.corrections(corrections);
        benchmark::DoNotOptimize(corrections);
        next = (next + 1) % targets.size();
        reached += left < 1e-4 * 1.83;
        ++solves;
    }
    state.counters["reached"] = double(reached) / double(solves);
}

// A solver of the table on the humanoid's arm (two-bone: its chain of 2); each solve from
// the last one's pose (fromStart false), or from the rest pose copied back each time.
void twoBoneSolver(benchmark::State& state, bool fromStart) {
    const Skeleton& s = humanoid();
    IkProblem p;
    p.settings.chainLength = 2;
    p.settings.tolerance = 1e-4f * skeletonSize(s);
    p.goals.push_back({});
    p.goals[0].effector = s.find("l_wrist");
    solveAll(state, s, p, *findIkSolver("two-bone"), reachableTargets(s, {s.find("l_shoulder"), s.find("l_elbow")}, {p.goals[0].effector}, 1), fromStart);
}

// CCD, FABRIK, DLS on a random 5-joint chain, to 1e-4 of its length.
void fiveJointChain(benchmark::State& state, const char* solver) {
    std::mt19937 rng(9);
    static const Skeleton s = randomChain(5, rng);
    float length = 0;
    for (int j = 1; j <= 5; ++j) length += s.joint(j).rest.translation.norm();
    IkProblem p;
    p.settings.chainLength = 5;
    p.settings.tolerance = 1e-4f * length;
    p.goals.push_back({});
    p.goals[0].effector = 5;
    solveAll(state, s, p, *findIkSolver(solver), reachableTargets(s, {0, 1, 2, 3, 4}, {5}, 2));
}

// The same chain with targets near full extension (97% to 99.5% of its reach, in random
// directions): where CCD and FABRIK converge slowly.
void fiveJointChainNearlyStraight(benchmark::State& state, const char* solver) {
    std::mt19937 rng(9);
    static const Skeleton s = randomChain(5, rng);
    float length = 0;
    for (int j = 1; j <= 5; ++j) length += s.joint(j).rest.translation.norm();
    std::vector<std::vector<Vec3>> targets;
    std::mt19937 pick(4);
    std::uniform_real_distribution<float> fraction(0.97f, 0.995f);
    for (int k = 0; k < kTargets; ++k)
        targets.push_back({s.restWorld(0).translation() + fraction(pick) * length * randomTurn(pick, 3.14f).toRotationMatrix().col(0)});
    IkProblem p;
    p.settings.chainLength = 5;
    p.settings.tolerance = 1e-4f * length;
    p.goals.push_back({});
    p.goals[0].effector = 5;
    solveAll(state, s, p, *findIkSolver(solver), targets);
}

// Four effectors at once on an 18-joint course skeleton: the four deepest leaves (hands and
// feet), each chain up to the root, to 1e-4 of the skeleton's size.
void fourEffectors(benchmark::State& state, const char* solver) {
    const Skeleton& s = courseModel(1)->skeleton;
    std::vector<int> leaves;
    for (int j = 0; j < s.size(); ++j)
        if (s.children(j).empty()) leaves.push_back(j);
    auto depth = [&](int j) { int d = 0; for (int p = s.joint(j).parent; p >= 0; p = s.joint(p).parent) ++d; return d; };
    std::sort(leaves.begin(), leaves.end(), [&](int a, int b) { return depth(a) > depth(b); });
    leaves.resize(4);
    std::vector<int> all(s.size());
    for (int j = 0; j < s.size(); ++j) all[j] = j;
    IkProblem p;
    p.settings.tolerance = 1e-4f * skeletonSize(s);
    for (int leaf : leaves) {
        IkGoal g;
        g.effector = leaf;
        p.goals.push_back(g);
    }
    solveAll(state, s, p, *findIkSolver(solver), reachableTargets(s, all, leaves, 3));
}

// Picking on a posed course model (13,336 vertices, 26,668 triangles): rays through random
// surface points from around it.
struct PickScene {
    Scene scene;
    std::vector<Ray> rays;
    explicit PickScene(int model) {
        scene.instances.emplace_back(courseModel(model));
        Instance& i = scene.instances[0];
        for (int j = 0; j < i.character().skeleton.size(); ++j)
            i.setJointTransform(j, 0.3f * std::sin(1.7f * j), 0.4f * std::cos(0.9f * j), 0.5f * std::sin(2.3f * j + 1));
        std::mt19937 rng(5);
        const std::vector<Vec3>& p = i.positions();
        const Bounds b = boundsOf(p);
        for (int k = 0; k < 256; ++k) {
            const Triangle& t = i.character().mesh.triangles[rng() % i.character().mesh.triangles.size()];
            const Vec3 aim = (p[t[0]] + p[t[1]] + p[t[2]]) / 3.0f;
            const Vec3 from = b.center() + 3.0f * b.radius() * randomTurn(rng, 3.14f).toRotationMatrix().col(0);
            rays.push_back({from, aim - from});
        }
    }
};

void pickQuery(benchmark::State& state, int model) {
    PickScene ps(model);
    ScenePicker picker;
    picker.pickMesh(ps.scene, ps.rays[0]);  // builds the tree
    std::size_t next = 0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(picker.pickMesh(ps.scene, ps.rays[next]));
        next = (next + 1) % ps.rays.size();
    }
}

// A pick right after a pose change: the tree refit to the new skinned positions, then the ray.
void pickAfterPoseChange(benchmark::State& state, int model) {
    PickScene ps(model);
    ScenePicker picker;
    picker.pickMesh(ps.scene, ps.rays[0]);
    Instance& instance = ps.scene.instances[0];
    const Pose a = instance.pose();
    Pose b = a;
    b[3].rotation = (b[3].rotation * Quat(Eigen::AngleAxisf(0.2f, Vec3::UnitX()))).normalized();
    (void)instance.positions();
    std::size_t next = 0;
    bool flip = false;
    for (auto _ : state) {
        state.PauseTiming();  // skinning is the renderer's cost already; the pick's is the refit
        instance.setPose(flip ? a : b);
        (void)instance.positions();
        flip = !flip;
        state.ResumeTiming();
        benchmark::DoNotOptimize(picker.pickMesh(ps.scene, ps.rays[next]));
        next = (next + 1) % ps.rays.size();
    }
}

// Baseline: the same rays against every triangle.
void pickEveryTriangle(benchmark::State& state, int model) {
    PickScene ps(model);
    const Instance& instance = ps.scene.instances[0];
    const std::vector<Vec3>& p = instance.positions();
    const std::vector<Triangle>& tris = instance.character().mesh.triangles;
    std::size_t next = 0;
    for (auto _ : state) {
        const Ray& r = ps.rays[next];
        next = (next + 1) % ps.rays.size();
        float best = std::numeric_limits<float>::infinity();
        for (const Triangle& t : tris) {
            const Vec3 e1 = p[t[1]] - p[t[0]], e2 = p[t[2]] - p[t[0]], h = r.direction.cross(e2);
            const float det = e1.dot(h);
            if (std::abs(det) < 1e-20f) continue;
            const Vec3 s = r.origin - p[t[0]];
            const float u = s.dot(h) / det;
            if (u < 0 || u > 1) continue;
            const Vec3 q = s.cross(e1);
            const float v = r.direction.dot(q) / det;
            if (v < 0 || u + v > 1) continue;
            const float tt = e2.dot(q) / det;
            if (tt > 0 && tt < best) best = tt;
        }
        benchmark::DoNotOptimize(best);
    }
}

}  // namespace

BENCHMARK_CAPTURE(fk, humanoid_22_joints, 0);
BENCHMARK_CAPTURE(fk, course_18_joints, 1);
BENCHMARK(twoBoneKernel)->Name("two_bone/kernel");
BENCHMARK_CAPTURE(twoBoneSolver, from_last, false)->Name("two_bone/solver");
BENCHMARK_CAPTURE(twoBoneSolver, from_start, true)->Name("two_bone/solver_pose_reset_each_time");
BENCHMARK_CAPTURE(fiveJointChain, ccd, "ccd")->Name("chain5/ccd");
BENCHMARK_CAPTURE(fiveJointChain, fabrik, "fabrik")->Name("chain5/fabrik");
BENCHMARK_CAPTURE(fiveJointChain, dls, "dls")->Name("chain5/dls");
BENCHMARK_CAPTURE(fiveJointChainNearlyStraight, ccd, "ccd")->Name("chain5_nearly_straight/ccd");
BENCHMARK_CAPTURE(fiveJointChainNearlyStraight, fabrik, "fabrik")->Name("chain5_nearly_straight/fabrik");
BENCHMARK_CAPTURE(fiveJointChainNearlyStraight, dls, "dls")->Name("chain5_nearly_straight/dls");
BENCHMARK_CAPTURE(fourEffectors, dls, "dls")->Name("four_effectors_18_joints/dls");
BENCHMARK_CAPTURE(fourEffectors, ccd, "ccd")->Name("four_effectors_18_joints/ccd");
BENCHMARK_CAPTURE(fourEffectors, fabrik, "fabrik")->Name("four_effectors_18_joints/fabrik");
BENCHMARK_CAPTURE(pickQuery, Model1, 1)->Name("pick/Model1/query");
BENCHMARK_CAPTURE(pickAfterPoseChange, Model1, 1)->Name("pick/Model1/after_pose_change");
BENCHMARK_CAPTURE(pickEveryTriangle, Model1, 1)->Name("pick/Model1/every_triangle");
BENCHMARK_CAPTURE(pickQuery, Model3, 3)->Name("pick/Model3/query");
BENCHMARK_CAPTURE(pickAfterPoseChange, Model3, 3)->Name("pick/Model3/after_pose_change");

BENCHMARK_MAIN();
