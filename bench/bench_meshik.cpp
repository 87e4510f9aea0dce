// Mesh IK (src/core/meshik): precomputation, factorization and one handle-drag update, on
// the course's Model1 with 4 examples, and on a bar from 1k to 50k vertices (scaling).
//
// The baseline for the drag update is the same Gauss-Newton step with the normal matrix
// factored again on every update: what reusing the factor per handle set saves.
#include <benchmark/benchmark.h>

#include <Eigen/SparseCholesky>
#include <array>
#include <cmath>
#include <map>
#include <utility>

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

// Each triangle split in four at its edge midpoints (no smoothing): the same surface with
// four times the triangles. Applied to the rest and to every example alike, so they keep
// one connectivity.
struct Subdivision {
    std::vector<Triangle> triangles;
    std::vector<std::array<std::uint32_t, 2>> midpoints;  // the edge each new vertex halves
};
Subdivision subdivide(int vertexCount, const std::vector<Triangle>& triangles) {
    Subdivision s;
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> edges;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
        const auto key = std::minmax(a, b);
        const auto [it, fresh] = edges.emplace(key, static_cast<std::uint32_t>(vertexCount + s.midpoints.size()));
        if (fresh) s.midpoints.push_back({a, b});
        return it->second;
    };
    for (const Triangle& t : triangles) {
        const std::uint32_t ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
        s.triangles.push_back({t[0], ab, ca});
        s.triangles.push_back({ab, t[1], bc});
        s.triangles.push_back({ca, bc, t[2]});
        s.triangles.push_back({ab, bc, ca});
    }
    return s;
}
std::vector<Vec3> subdivided(const Subdivision& s, std::vector<Vec3> positions) {
    for (const auto& [a, b] : s.midpoints) positions.push_back(0.5f * (positions[a] + positions[b]));
    return positions;
}

// Model1 subdivided once: 53,338 vertices with a character's connectivity.
const Setup& model1Subdivided() {
    static const Setup s = [] {
        const Setup& coarse = model1();
        const Mesh& mesh = coarse.character->mesh;
        const Subdivision sub = subdivide(mesh.vertexCount(), mesh.triangles);
        auto c = std::make_shared<Character>();
        c->name = "Model1 subdivided";
        c->mesh.positions = subdivided(sub, mesh.positions);
        c->mesh.triangles = sub.triangles;
        Setup s;
        s.character = c;
        for (const ExampleMesh& e : coarse.examples) s.examples.push_back({e.name, subdivided(sub, e.positions)});
        s.handles = coarse.handles;  // the original vertices keep their indices
        s.targets = coarse.targets;
        s.dragged = coarse.dragged;
        s.step = coarse.step;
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
    if (state.range(0) == -1) return model1Subdivided();
    static std::map<std::int64_t, Setup> bars;
    auto it = bars.find(state.range(0));
    if (it == bars.end()) it = bars.emplace(state.range(0), bar(static_cast<int>(state.range(0)))).first;
    return it->second;
}

void label(benchmark::State& state, const Setup& s) {
    state.SetLabel((state.range(0) == 0  ? "Model1 "
                    : state.range(0) < 0 ? "Model1 subdivided "
                                         : "bar ") +
                   std::to_string(s.character->mesh.vertexCount()) + " vertices, " + std::to_string(s.examples.size()) +
                   " examples");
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

// The back-substitutions of one Gauss-Newton step with 4 examples: 3 (4 + 1) + 3 = 18
// right-hand sides against Model1's factor, by Eigen's solve (one pass over the factor per
// column: the plain baseline) and by SparseCholesky's (all columns in one pass).
Eigen::SparseMatrix<double> model1NormalMatrix() {
    const Setup& s = model1();
    const GradientOperator g(s.character->mesh.positions, s.character->mesh.triangles);
    const ConstraintRegions r = constraintRegions(g, s.handles, {});
    return g.normalMatrix(r.frameWeights, r.unknown, r.unknownCount);
}
void MeshIkBackSubstitutionEigen(benchmark::State& state) {
    const Eigen::SparseMatrix<double> A = model1NormalMatrix();
    const Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>> llt(A);
    const Eigen::MatrixXd b = Eigen::MatrixXd::Random(A.rows(), 18);
    Eigen::MatrixXd x;
    for (auto _ : state) {
        x = llt.solve(b);
        benchmark::DoNotOptimize(x.data());
    }
}
void MeshIkBackSubstitutionBlocked(benchmark::State& state) {
    const Eigen::SparseMatrix<double> A = model1NormalMatrix();
    SparseCholesky factor;
    factor.factor(A);
    const RowMatrix b = RowMatrix::Random(A.rows(), 18);
    RowMatrix x;
    for (auto _ : state) {
        factor.solve(b, x);
        benchmark::DoNotOptimize(x.data());
    }
    state.counters["factor_nonzeros"] = static_cast<double>(factor.factorNonZeros());
}

void sizes(benchmark::internal::Benchmark* b) {
    b->Arg(0);   // Model1
    b->Arg(-1);  // Model1 subdivided
    for (int n : {1000, 2000, 5000, 13336, 25000, 50000}) b->Arg(n);
    b->Unit(benchmark::kMillisecond);
}

}  // namespace

BENCHMARK(MeshIkPrecompute)->Apply(sizes);
BENCHMARK(MeshIkFactorize)->Apply(sizes);
BENCHMARK(MeshIkDragUpdate)->Apply(sizes);
BENCHMARK(MeshIkDragUpdateRefactoring)->Apply(sizes);
BENCHMARK(MeshIkBackSubstitutionEigen)->Unit(benchmark::kMillisecond);
BENCHMARK(MeshIkBackSubstitutionBlocked)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
