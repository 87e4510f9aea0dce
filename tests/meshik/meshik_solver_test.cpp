// The mesh IK solve: what the "done when" asks, on a bar bent by skinning and on a
// course model, and the deformation-transfer special case against an independent solve.
#include "core/meshik/meshik_solver.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "meshik_scenes.hpp"
#include "test_support.hpp"

using namespace marionette;
using namespace marionette::meshik;
using namespace meshik_scenes;

namespace {

float maxDistance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    float d = 0.0f;
    for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).norm());
    return d;
}

// The bar with four examples: the rest, bent one way, bent the other, bent and twisted.
struct BarScene {
    CharacterPtr character = bar();
    std::vector<ExampleMesh> examples =
        examplesFromPoses(character,
                          std::vector<Pose>{Pose::rest(character->skeleton), barPose(*character, 0.7f),
                                            barPose(*character, -0.7f), barPose(*character, 0.4f, 1.0f)},
                          {"rest", "left", "right", "twist"}, method("lbs"));
    FeatureSpacePtr space =
        std::make_shared<FeatureSpace>(character->mesh.positions, character->mesh.triangles, examples);
    float diag = diagonal(character->mesh.positions);
    // The bottom cap and the top cap: the vertices within 0.05 of the bar's ends.
    std::vector<int> ends() const {
        std::vector<int> out;
        for (int v = 0; v < character->mesh.vertexCount(); ++v) {
            const float y = character->mesh.positions[v].y();
            if (y < 0.05f || y > 2.95f) out.push_back(v);
        }
        return out;
    }
};

}  // namespace

TEST(MeshIkSolver, HandlesMeetTheirTargets) {
    BarScene s;
    MeshIkSolver solver(s.space);
    const std::vector<int> handles = {0, s.character->mesh.vertexCount() - 1, 300};
    std::vector<Vec3> targets = at(s.character->mesh.positions, handles);
    targets[1] += Vec3(1.0f, -0.6f, 0.3f);  // the tip, far
    targets[2] += Vec3(0.0f, 0.0f, -0.2f);
    solver.setConstraints(handles);
    const SolveReport r = solver.solve(targets);
    for (std::size_t i = 0; i < handles.size(); ++i)
        EXPECT_LT((solver.positions()[handles[i]] - targets[i]).norm(), 1e-4f * s.diag) << i;
    EXPECT_GT(r.iterations, 0);
    EXPECT_TRUE(std::isfinite(r.residual));
}

TEST(MeshIkSolver, HandlesFromAnExampleReproduceIt) {
    BarScene s;
    const std::vector<int> handles = spreadVertices(s.character->mesh.vertexCount(), 6);
    for (int e = 0; e < 4; ++e) {
        MeshIkSolver solver(s.space);
        solver.setConstraints(handles);
        // From the average of the examples, not from the answer: Gauss-Newton has to find it.
        const SolveReport r = solver.solve(at(s.examples[e].positions, handles));
        EXPECT_LT(maxDistance(solver.positions(), s.examples[e].positions), 1e-3f * s.diag) << s.examples[e].name;
        EXPECT_NEAR(solver.weights()[e], 1.0, 1e-3) << s.examples[e].name;
        EXPECT_TRUE(r.converged);
    }
}

TEST(MeshIkSolver, TheBestExampleIsAColdStart) {
    BarScene s;
    const std::vector<int> handles = spreadVertices(s.character->mesh.vertexCount(), 6);
    MeshIkSolver solver(s.space);
    solver.setConstraints(handles);
    const std::vector<Vec3> targets = at(s.examples[2].positions, handles);
    solver.startFromBestExample(targets);
    EXPECT_EQ(solver.weights()[2], 1.0);
    const SolveReport r = solver.solve(targets);
    EXPECT_EQ(r.iterations, 0);  // an exact fit already
    EXPECT_LT(maxDistance(solver.positions(), s.examples[2].positions), 1e-4f * s.diag);
}

TEST(MeshIkSolver, MovingEveryHandleByAVectorMovesTheResultByIt) {
    BarScene s;
    const std::vector<int> handles = s.ends();
    std::vector<Vec3> targets = at(s.examples[3].positions, handles);
    for (Vec3& t : targets) t += Vec3(0.3f, 0.1f, 0.0f) * (t.y() > 1.5f ? 1.0f : 0.0f);  // drag the top cap
    MeshIkSolver a(s.space), b(s.space);
    a.setConstraints(handles);
    b.setConstraints(handles);
    const Vec3 shift(2.0f, -1.0f, 0.5f);
    std::vector<Vec3> shifted = targets;
    for (Vec3& t : shifted) t += shift;
    a.solve(targets);
    b.solve(shifted);
    for (int v = 0; v < s.character->mesh.vertexCount(); ++v)
        ASSERT_LT((b.positions()[v] - a.positions()[v] - shift).norm(), 1e-5f * s.diag) << v;
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(a.weights()[i], b.weights()[i], 1e-6);
}

TEST(MeshIkSolver, AFrozenRegionStaysWhereItIs) {
    BarScene s;
    MeshIkSolver solver(s.space);
    std::vector<int> frozen, tip;
    for (int v = 0; v < s.character->mesh.vertexCount(); ++v) {
        const float y = s.character->mesh.positions[v].y();
        if (y < 1.2f) frozen.push_back(v);
        if (y > 2.95f) tip.push_back(v);
    }
    // Pose it first, then freeze the lower part where it is now and drag the tip.
    solver.setConstraints(tip);
    solver.solve(at(s.examples[1].positions, tip));
    const std::vector<Vec3> before = solver.positions();
    solver.setConstraints(tip, frozen);
    std::vector<Vec3> targets = at(before, tip);
    for (Vec3& t : targets) t += Vec3(-1.2f, -0.4f, 0.3f);
    solver.solve(targets);
    float frozenMoved = 0.0f, tipMoved = 0.0f;
    for (int v : frozen) frozenMoved = std::max(frozenMoved, (solver.positions()[v] - before[v]).norm());
    for (int v : tip) tipMoved = std::max(tipMoved, (solver.positions()[v] - before[v]).norm());
    EXPECT_LT(frozenMoved, 1e-6f);
    EXPECT_GT(tipMoved, 1.0f);
    // The frozen triangles leave the energy, so they do not vote for the weights.
    int silent = 0;
    for (double w : solver.regions().frameWeights) silent += w == 0.0;
    EXPECT_GT(silent, 100);
}

TEST(MeshIkSolver, OneFactorizationPerHandleSetAndWarmStarts) {
    BarScene s;
    MeshIkSolver solver(s.space);
    const std::vector<int> handles = s.ends();
    solver.setConstraints(handles);
    std::vector<Vec3> targets = at(s.character->mesh.positions, handles);
    SolveReport first, later;
    for (int frame = 1; frame <= 10; ++frame) {
        std::vector<Vec3> moved = targets;
        for (Vec3& t : moved)
            if (t.y() > 1.5f) t += Vec3(0.08f * frame, -0.02f * frame, 0.0f);
        (frame == 1 ? first : later) = solver.solve(moved);
    }
    EXPECT_EQ(solver.factorizations(), 1);
    // A small move from the last frame's weights converges in fewer steps than the first one.
    EXPECT_LE(later.iterations, first.iterations);
    EXPECT_TRUE(later.converged);
}

TEST(MeshIkSolver, GaussNewtonLowersTheEnergy) {
    BarScene s;
    MeshIkSolver solver(s.space);
    const std::vector<int> handles = s.ends();
    solver.setConstraints(handles);
    std::vector<Vec3> targets = at(s.examples[3].positions, handles);
    for (Vec3& t : targets) t += Vec3(0.2f, 0, 0) * (t.y() > 1.5f);
    SolveOptions none;
    none.maxIterations = 0;
    const double start = solver.solve(targets, none).energy;
    const SolveReport r = solver.solve(targets);
    EXPECT_LT(r.energy, 0.5 * start);
    double sum = 0.0;
    for (double w : solver.weights()) sum += w;
    EXPECT_NEAR(sum, 1.0, 1e-12);  // affine weights
}

TEST(MeshIkSolver, PiecesWithoutHandlesAreAnchored) {
    // Two bars side by side in one mesh; handles on the first only.
    const CharacterPtr one = bar(10, 8);
    Mesh two = one->mesh;
    const auto n = static_cast<std::uint32_t>(one->mesh.vertexCount());
    for (const Vec3& p : one->mesh.positions) two.positions.push_back(p + Vec3(2, 0, 0));
    for (const Triangle& t : one->mesh.triangles) two.triangles.push_back({t[0] + n, t[1] + n, t[2] + n});
    std::vector<ExampleMesh> examples = {{"rest", two.positions}, {"moved", two.positions}};
    for (std::size_t v = 0; v < n; ++v) examples[1].positions[v].x() += 0.1f * examples[1].positions[v].y();
    MeshIkSolver solver(std::make_shared<FeatureSpace>(two.positions, two.triangles, examples));
    const std::vector<int> handles = {0, static_cast<int>(n) - 1};
    solver.setConstraints(handles);
    ASSERT_EQ(solver.regions().anchors.size(), 1u);
    EXPECT_GE(solver.regions().anchors[0], static_cast<int>(n));
    std::vector<Vec3> targets = at(two.positions, handles);
    targets[1] += Vec3(0.5f, 0, 0);
    const SolveReport r = solver.solve(targets);
    EXPECT_TRUE(std::isfinite(r.energy));
    for (const Vec3& p : solver.positions()) ASSERT_TRUE(p.allFinite());
    const int anchor = solver.regions().anchors[0];
    EXPECT_EQ(solver.positions()[anchor], two.positions[anchor]);
}

// One example: the weights are fixed and mesh IK is deformation transfer's linear solve.
// The reference below is built independently, the way deformation transfer writes it: the
// fourth vertex of every triangle is an unknown of its own, the full 3x3 gradient is the
// target, and the least-squares problem is solved densely.
TEST(MeshIkSolver, OneExampleIsTheDeformationTransferSolve) {
    const CharacterPtr c = bar(6, 5);
    const Mesh& mesh = c->mesh;
    const auto example = examplesFromPoses(c, std::vector<Pose>{barPose(*c, 0.9f, 0.4f)}, {}, method("dqs"));
    const auto space = std::make_shared<FeatureSpace>(mesh.positions, mesh.triangles, example);
    const std::vector<int> handles = {0, 7, mesh.vertexCount() - 1};
    std::vector<Vec3> targets = at(example[0].positions, handles);
    targets[2] += Vec3(0.4f, 0.3f, -0.2f);  // not reachable exactly: a real compromise

    MeshIkSolver solver(space);
    solver.setConstraints(handles);
    const SolveReport report = solver.solve(targets);
    EXPECT_EQ(report.iterations, 0);

    // Unknowns: every vertex, then every triangle's fourth vertex; the handles are known.
    // The coefficients are the same for x, y and z: one matrix, three right-hand sides.
    const int n = mesh.vertexCount(), m = mesh.triangleCount();
    std::vector<int> column(static_cast<std::size_t>(n + m), -1);
    int unknowns = 0;
    for (int v = 0; v < n + m; ++v)
        if (std::find(handles.begin(), handles.end(), v) == handles.end()) column[v] = unknowns++;
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3 * m, unknowns);
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(3 * m, 3);
    const GradientOperator& g = space->gradient();
    ASSERT_EQ(g.frameCount(), m);
    for (int j = 0; j < m; ++j) {
        const Triangle& t = mesh.triangles[j];
        const TriangleFrame& f = g.frames()[j];
        const auto& x = example[0].positions;
        const Mat3d target =
            deformationGradient(f, x[t[0]].cast<double>(), x[t[1]].cast<double>(), x[t[2]].cast<double>());
        // T = [x1 - x0, x2 - x0, x3 - x0] Vinv with x3 the fourth vertex.
        const Mat3d& Vinv = f.restEdgesInverse;
        const int corner[4] = {static_cast<int>(t[0]), static_cast<int>(t[1]), static_cast<int>(t[2]), n + j};
        const double sqrtArea = std::sqrt(f.area);
        for (int col = 0; col < 3; ++col) {
            const int row = 3 * j + col;
            const double coefficient[4] = {-(Vinv(0, col) + Vinv(1, col) + Vinv(2, col)), Vinv(0, col), Vinv(1, col),
                                           Vinv(2, col)};
            B.row(row) = sqrtArea * target.col(col).transpose();
            for (int k = 0; k < 4; ++k) {
                const auto h = std::find(handles.begin(), handles.end(), corner[k]);
                if (h != handles.end())
                    B.row(row) -= sqrtArea * coefficient[k] * targets[h - handles.begin()].cast<double>().transpose();
                else
                    A(row, column[corner[k]]) += sqrtArea * coefficient[k];
            }
        }
    }
    const Eigen::MatrixXd solution = A.colPivHouseholderQr().solve(B);
    for (int v = 0; v < n; ++v) {
        if (column[v] < 0) continue;
        const Vec3 reference = solution.row(column[v]).transpose().cast<float>();
        ASSERT_LT((solver.positions()[v] - reference).norm(), 1e-5f) << v;
    }
}

// Examples from a course character's skinned poses; handles taken from a skinned pose
// halfway between them. The skeleton is not used by the solve.
TEST(MeshIkSolver, AHalfwayPoseOfACourseModelFromItsHandles) {
    SKIP_WITHOUT_COURSE_DATA();
    const CharacterPtr c = loadCourseModel(1);
    const auto examples = examplesFromPoses(c, std::vector<Pose>{model1Pose(*c, 0.0f), model1Pose(*c, 1.0f)},
                                            {"rest", "stride"}, method("lbs"));
    Pose halfway;
    blendPoses(model1Pose(*c, 0.0f), model1Pose(*c, 1.0f), 0.5f, halfway);
    const auto truth = examplesFromPoses(c, std::vector<Pose>{halfway}, {}, method("lbs"))[0].positions;
    const float diag = diagonal(truth);

    MeshIkSolver solver(std::make_shared<FeatureSpace>(c->mesh.positions, c->mesh.triangles, examples));
    // Head, hands, feet, hips: the vertices farthest along a few directions.
    std::vector<int> handles;
    for (const Vec3& d : {Vec3(0, 1, 0), Vec3(1, -0.3f, 0), Vec3(-1, -0.3f, 0), Vec3(0.3f, -1, 0.2f),
                          Vec3(-0.3f, -1, 0.2f), Vec3(0, -1, -1), Vec3(0, 0, 1), Vec3(0, 0, -1)}) {
        int best = 0;
        for (int v = 1; v < c->mesh.vertexCount(); ++v)
            if (truth[v].dot(d) > truth[best].dot(d)) best = v;
        handles.push_back(best);
    }
    solver.setConstraints(handles);
    solver.startFromBestExample(at(truth, handles));
    const SolveReport r = solver.solve(at(truth, handles));
    const float err = maxDistance(solver.positions(), truth);
    EXPECT_LT(err, 0.03f * diag) << "max error " << err / diag << " of the diagonal";
    EXPECT_NEAR(solver.weights()[1], 0.5, 0.15);
    RecordProperty("max_error_over_diagonal", std::to_string(err / diag));
    RecordProperty("iterations", r.iterations);
}
