// The features of mesh IK: deformation gradients, their polar decomposition, the gradient
// operator G, and the blended feature space with its Jacobian.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "core/meshik/deformation_features.hpp"
#include "core/meshik/feature_space.hpp"
#include "core/meshik/gradient_operator.hpp"
#include "meshik_scenes.hpp"
#include "test_support.hpp"
#include "random_draws.hpp"

using namespace marionette;
using namespace marionette::meshik;

namespace {
const std::vector<Vec3> kTriangle = {Vec3(0.1f, 0.2f, 0.0f), Vec3(1.2f, 0.1f, 0.3f), Vec3(0.4f, 0.9f, -0.2f)};
const std::vector<Triangle> kOneTriangle = {{0, 1, 2}};

Mat3d rotation(double angle, const Vec3d& axis) {
    return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

Mat3d gradientOf(const GradientOperator& g, const std::vector<Vec3>& deformed) {
    const TriangleFrame& f = g.frames()[0];
    return deformationGradient(f, deformed[0].cast<double>(), deformed[1].cast<double>(), deformed[2].cast<double>());
}

std::vector<Vec3> mapped(const std::vector<Vec3>& points, const Mat3d& A, const Vec3d& t) {
    std::vector<Vec3> out;
    for (const Vec3& p : points) out.push_back((A * p.cast<double>() + t).cast<float>());
    return out;
}
}  // namespace

TEST(DeformationGradient, OfARigidMotionIsItsRotation) {
    const GradientOperator g(kTriangle, kOneTriangle);
    const Mat3d R = rotation(1.1, Vec3d(0.3, -1, 0.2));
    EXPECT_LT((gradientOf(g, mapped(kTriangle, R, Vec3d(3, -2, 1))) - R).norm(), 1e-6);
}

TEST(DeformationGradient, OfASimilarityIsItsLinearPart) {
    // The fourth vertex n / sqrt|n| scales like the edges: T = s R exactly.
    const GradientOperator g(kTriangle, kOneTriangle);
    const Mat3d A = 2.5 * rotation(-0.4, Vec3d(1, 1, 0));
    EXPECT_LT((gradientOf(g, mapped(kTriangle, A, Vec3d(0.5, 0, 0))) - A).norm(), 1e-5);
}

TEST(DeformationGradient, MapsTheRestEdgesToTheDeformedOnes) {
    const GradientOperator g(kTriangle, kOneTriangle);
    Mat3d A;
    A << 1.3, 0.2, -0.4, 0.1, 0.7, 0.5, -0.3, 0.6, 1.8;  // a shear, not a similarity
    const std::vector<Vec3> deformed = mapped(kTriangle, A, Vec3d::Zero());
    const Mat3d T = gradientOf(g, deformed);
    for (int k : {1, 2}) {
        const Vec3d rest = (kTriangle[k] - kTriangle[0]).cast<double>();
        EXPECT_LT((T * rest - (deformed[k] - deformed[0]).cast<double>()).norm(), 1e-5);
    }
}

TEST(PolarDecomposition, RecoversRotationAndStretch) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 50; ++trial) {
        const double angle = 3.0 * u(rng);
        const Mat3d R = rotation(angle, drawVec3<Vec3d>(u, rng) + Vec3d(0, 0, 1.5));
        Mat3d B = Mat3d::Random();
        const Mat3d S = B * B.transpose() + 0.1 * Mat3d::Identity();  // symmetric positive definite
        const PolarDecomposition p = polarDecomposition(R * S);
        EXPECT_LT((p.rotation - R).norm(), 1e-9);
        EXPECT_LT((p.stretch - S).norm(), 1e-9);
    }
}

TEST(PolarDecomposition, AnInvertedTriangleKeepsAProperRotation) {
    const Mat3d T = rotation(0.7, Vec3d(0, 1, 0)) * Eigen::Vector3d(2.0, 1.0, -0.5).asDiagonal();
    const PolarDecomposition p = polarDecomposition(T);
    EXPECT_NEAR(p.rotation.determinant(), 1.0, 1e-12);
    EXPECT_LT((p.rotation * p.rotation.transpose() - Mat3d::Identity()).norm(), 1e-12);
    EXPECT_LT((p.stretch - p.stretch.transpose()).norm(), 1e-12);
    EXPECT_LT((p.rotation * p.stretch - T).norm(), 1e-12);
}

TEST(PolarDecomposition, ASingularGradientStillDecomposes) {
    Mat3d T = Mat3d::Zero();
    T(0, 0) = 1.0;
    T(1, 0) = 1.0;  // everything onto one line
    const PolarDecomposition p = polarDecomposition(T);
    EXPECT_NEAR(p.rotation.determinant(), 1.0, 1e-12);
    EXPECT_LT((p.rotation * p.stretch - T).norm(), 1e-12);
}

TEST(GradientOperator, GradientOfAnAffineFieldIsItsLinearPartInThePlane) {
    const CharacterPtr bar = meshik_scenes::bar(8, 6);
    const GradientOperator g(bar->mesh.positions, bar->mesh.triangles);
    ASSERT_EQ(g.frameCount(), bar->mesh.triangleCount());
    Mat3d A;
    A << 0.9, -0.3, 0.2, 0.4, 1.1, 0.0, -0.2, 0.5, 0.8;
    VertexField x(g.vertexCount(), 3);
    for (int v = 0; v < g.vertexCount(); ++v)
        x.row(v) = (A * bar->mesh.positions[v].cast<double>() + Vec3d(1, 2, 3)).transpose();
    TriangleField gx;
    g.apply(x, gx);
    for (int j = 0; j < g.frameCount(); ++j) {
        const Plane expected = A * g.frames()[j].plane;
        for (int k = 0; k < 2; ++k) EXPECT_LT((gx.row(2 * j + k).transpose() - expected.col(k)).norm(), 1e-5) << j;
    }
}

TEST(GradientOperator, TransposeIsTheAdjointUnderTheAreaWeights) {
    const CharacterPtr bar = meshik_scenes::bar(8, 6);
    const GradientOperator g(bar->mesh.positions, bar->mesh.triangles);
    std::vector<double> areas;
    for (const TriangleFrame& f : g.frames()) areas.push_back(f.area);
    const VertexField x = VertexField::Random(g.vertexCount(), 3);
    const TriangleField f = TriangleField::Random(2 * g.frameCount(), 3);
    TriangleField gx;
    g.apply(x, gx);
    VertexField gtf;
    g.applyTransposeWeighted(f, areas, gtf);
    EXPECT_NEAR(GradientOperator::weightedDot(gx, f, areas), x.cwiseProduct(gtf).sum(), 1e-9);
}

TEST(GradientOperator, NormalMatrixIsTheCotangentLaplacian) {
    // For one triangle: entry (u, v) = -(cot of the angle opposite edge uv) / 2.
    const GradientOperator g(kTriangle, kOneTriangle);
    const std::vector<int> all = {0, 1, 2};
    const Eigen::MatrixXd L = Eigen::MatrixXd(g.normalMatrix(std::vector<double>{g.frames()[0].area}, all, 3));
    auto cotAt = [&](int at, int a, int b) {
        const Vec3d u = (kTriangle[a] - kTriangle[at]).cast<double>(),
                    v = (kTriangle[b] - kTriangle[at]).cast<double>();
        return u.dot(v) / u.cross(v).norm();
    };
    EXPECT_NEAR(L(1, 0), -0.5 * cotAt(2, 0, 1), 1e-6);
    EXPECT_NEAR(L(2, 0), -0.5 * cotAt(1, 0, 2), 1e-6);
    EXPECT_NEAR(L(2, 1), -0.5 * cotAt(0, 1, 2), 1e-6);
    EXPECT_NEAR(L(0, 0), 0.5 * (cotAt(2, 0, 1) + cotAt(1, 0, 2)), 1e-6);
    EXPECT_EQ(L(0, 1), 0.0);  // lower triangle only
}

TEST(GradientOperator, LeavesOutDegenerateTriangles) {
    std::vector<Vec3> points = kTriangle;
    points.push_back(Vec3(0.5f, 0.5f, 0.0f));
    points.push_back(0.5f * (points[0] + points[3]));  // on the segment 0-3: a zero-area triangle
    const std::vector<Triangle> tris = {{0, 1, 2}, {0, 3, 4}, {0, 0, 1}};
    const GradientOperator g(points, tris);
    ASSERT_EQ(g.frameCount(), 1);
    EXPECT_EQ(g.triangleOfFrame()[0], 0);
}

TEST(FeatureSpace, AnExampleAloneGivesItsOwnGradients) {
    const CharacterPtr bar = meshik_scenes::bar(10, 8);
    const auto examples = examplesFromPoses(
        bar, std::vector<Pose>{meshik_scenes::barPose(*bar, 0.6f), meshik_scenes::barPose(*bar, -0.9f, 0.5f)}, {},
        method("lbs"));
    const FeatureSpace space(bar->mesh.positions, bar->mesh.triangles, examples);
    TriangleField f;
    space.evaluate(std::vector<double>{0.0, 1.0}, f);
    const GradientOperator& g = space.gradient();
    for (int j = 0; j < g.frameCount(); ++j) {
        const TriangleFrame& fr = g.frames()[j];
        const auto& x = examples[1].positions;
        const Plane expected = deformationGradient(fr, x[fr.vertices[0]].cast<double>(),
                                                   x[fr.vertices[1]].cast<double>(), x[fr.vertices[2]].cast<double>()) *
                               fr.plane;
        for (int k = 0; k < 2; ++k) ASSERT_LT((f.row(2 * j + k).transpose() - expected.col(k)).norm(), 1e-6) << j;
    }
}

TEST(FeatureSpace, JacobianMatchesFiniteDifferences) {
    const CharacterPtr bar = meshik_scenes::bar(10, 8);
    const auto examples =
        examplesFromPoses(bar,
                          std::vector<Pose>{Pose::rest(bar->skeleton), meshik_scenes::barPose(*bar, 1.2f),
                                            meshik_scenes::barPose(*bar, -0.7f, 0.9f)},
                          {}, method("dqs"));
    const FeatureSpace space(bar->mesh.positions, bar->mesh.triangles, examples);
    const std::vector<double> w = {0.2, 0.5, 0.3};
    TriangleField f;
    std::vector<TriangleField> J;
    space.evaluate(w, f, &J);
    ASSERT_EQ(J.size(), 3u);
    for (int i = 0; i < 3; ++i) {
        const double h = 1e-6;
        std::vector<double> plus = w, minus = w;
        plus[i] += h;
        minus[i] -= h;
        TriangleField fp, fm;
        space.evaluate(plus, fp);
        space.evaluate(minus, fm);
        const TriangleField numeric = (fp - fm) / (2 * h);
        EXPECT_LT((numeric - J[i]).cwiseAbs().maxCoeff(), 1e-6) << "example " << i;
    }
}
