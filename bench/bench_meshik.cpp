// Mesh IK (src/core/meshik): precomputation, factorization and one handle-drag update, on
// the course's Model1 with 4 examples, and on a bar from 1k to 50k vertices (scaling).
//
// The baseline for the drag update is the same Gauss-Newton step with the normal matrix
// factored again on every update: what reusing the factor per handle set saves.
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/io/asset_spec.hpp"
#include "core/meshik/meshik_solver.hpp"
#include "meshik_scenes.hpp"

using namespace marionette;
using namespace marionette::meshik;
using namespace meshik_scenes;

namespace {

struct Setup {
    CharacterPtr character;
    std::vector<ExampleMesh> examples;
    std::vector<int> handles;
    std::vector<Vec3> targets;  // where a drag starts: handles on a pose between the examples
    int dragged = 0;            // the handle that the drag moves
    float step = 0.0f;          // how far one update moves it
};

// Vertices farthest along a few directions: head, hands, feet, front, back.
std::vector<int> extremities(const std::vector<Vec3>& p) {
    std::vector<int> out;
    for (const Vec3& d : {Vec3(0, 1, 0), Vec3(1, -0.3f, 0), Vec3(-1, -0.3f, 0), Vec3(0.3f, -1, 0.2f),
                          Vec3(-0.3f, -1, 0.2f), Vec3(0, 0, 1), Vec3(0, 0, -1)}) {
        int best = 0;
        for (int v = 1; v < static_cast<int>(p.size()); ++v)
            if (p[v].dot(d) > p[best].dot(d)) best = v;
        out.push_back(best);
    }
    return out;
}

const Setup& model1() {
    static const Setup s = [] {
        Setup s;
        s.character = loadCharacter(AssetSpec::fromArgument(std::string(MARIONETTE_COURSE_DATA) + "/Model1"));
        const Character& c = *s.character;
        const SkinningMethod& lbs = *findSkinningMethod("lbs");
        Pose armsDown = Pose::rest(c.skeleton);
        setJointEuler(c.skeleton, armsDown, 13, Vec3(0, 0, 0.6f));
        setJointEuler(c.skeleton, armsDown, 16, Vec3(0, 0, -0.6f));
        s.examples = examplesFromPoses(
            s.character, std::vector<Pose>{Pose::rest(c.skeleton), model1Pose(c, 1.0f), model1Pose(c, -0.7f), armsDown},
            {"rest", "stride", "back", "arms down"}, lbs);
        Pose between;
        blendPoses(Pose::rest(c.skeleton), model1Pose(c, 1.0f), 0.4f, between);
        const auto start = examplesFromPoses(s.character, std::vector<Pose>{between}, {}, lbs)[0].positions;
        s.handles = extremities(start);
        s.targets = at(start, s.handles);
        s.dragged = 1;  // a hand
        s.step = 0.002f * diagonal(start);
        return s;
    }();
    return s;
}

// A bar of about `vertices` vertices with nearly equilateral triangles, 4 examples.
Setup bar(int vertices) {
    Setup s;
    const int sides = std::max(8, static_cast<int>(std::lround(std::sqrt(vertices / 1.58))));
    const int rings = static_cast<int>(std::lround(static_cast<double>(vertices - 2) / sides)) + 1;
    s.character = meshik_scenes::bar(rings, sides);
    const Character& c = *s.character;
    const SkinningMethod& lbs = *findSkinningMethod("lbs");
    s.examples = examplesFromPoses(
        s.character,
        std::vector<Pose>{Pose::rest(c.skeleton), barPose(c, 0.7f), barPose(c, -0.7f), barPose(c, 0.4f, 1.0f)}, {},
        lbs);
    const auto start = examplesFromPoses(s.character, std::vector<Pose>{barPose(c, 0.3f)}, {}, lbs)[0].positions;
    s.handles = {0, c.mesh.vertexCount() - 1};  // the two poles
    s.targets = at(start, s.handles);
    s.dragged = 1;
    s.step = 0.002f * diagonal(start);
    return s;
}

const Setup& setupFor(const benchmark::State& state) {
    if (state.range(0) == 0) return model1();
    static std::map<std::int64_t, Setup> bars;
    auto it = bars.find(state.range(0));
    if (it == bars.end()) it = bars.emplace(state.range(0), bar(static_cast<int>(state.range(0)))).first;
    return it->second;
}

void label(benchmark::State& state, const Setup& s) {
    state.SetLabel((state.range(0) == 0 ? "Model1 " : "bar ") + std::to_string(s.character->mesh.vertexCount()) +
                   " vertices, " + std::to_string(s.examples.size()) + " examples");
    state.counters["vertices"] = s.character->mesh.vertexCount();
}

// Features of every example: deformation gradients, polar decompositions, logarithms.
void MeshIkPrecompute(benchmark::State& state) {
    const Setup& s = setupFor(state);
    for (auto _ : state)
        benchmark::DoNotOptimize(FeatureSpace(s.character->mesh.positions, s.character->mesh.triangles, s.examples));
    label(state, s);
}

// The sparse Cholesky factorization of the normal matrix for a handle set.
void MeshIkFactorize(benchmark::State& state) {
    const Setup& s = setupFor(state);
    MeshIkSolver solver(
        std::make_shared<FeatureSpace>(s.character->mesh.positions, s.character->mesh.triangles, s.examples));
    for (auto _ : state) solver.setConstraints(s.handles);
    label(state, s);
}

// One drag update: the handle moves a little, one Gauss-Newton step from the last weights.
void dragUpdates(benchmark::State& state, bool refactor) {
    const Setup& s = setupFor(state);
    MeshIkSolver solver(
        std::make_shared<FeatureSpace>(s.character->mesh.positions, s.character->mesh.triangles, s.examples));
    solver.setConstraints(s.handles);
    std::vector<Vec3> targets = s.targets;
    solver.startFromBestExample(targets);
    solver.solve(targets);
    SolveOptions one;
    one.maxIterations = 1;
    int frame = 0;
    for (auto _ : state) {
        // Back and forth along x, so the drag stays near the start however long it runs.
        targets[s.dragged].x() += (frame++ / 50) % 2 == 0 ? s.step : -s.step;
        if (refactor) solver.setConstraints(s.handles);
        benchmark::DoNotOptimize(solver.solve(targets, one));
    }
    label(state, s);
}
void MeshIkDragUpdate(benchmark::State& state) { dragUpdates(state, false); }
void MeshIkDragUpdateRefactoring(benchmark::State& state) { dragUpdates(state, true); }

void sizes(benchmark::internal::Benchmark* b) {
    b->Arg(0);  // Model1
    for (int n : {1000, 2000, 5000, 13336, 25000, 50000}) b->Arg(n);
    b->Unit(benchmark::kMillisecond);
}

}  // namespace

BENCHMARK(MeshIkPrecompute)->Apply(sizes);
BENCHMARK(MeshIkFactorize)->Apply(sizes);
BENCHMARK(MeshIkDragUpdate)->Apply(sizes);
BENCHMARK(MeshIkDragUpdateRefactoring)->Apply(sizes);

BENCHMARK_MAIN();
