// The artifact metrics against values computed by hand on a cube and on a cylinder.
#include <gtest/gtest.h>

#include <cmath>

#include "core/metrics/deformation_metrics.hpp"
#include "core/skinning/tube_rig.hpp"

using namespace marionette;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A cube of side 2 about the origin, triangles facing out, every vertex on joint 0.
CharacterPtr cube() {
    auto c = std::make_shared<Character>();
    for (int i = 0; i < 8; ++i) c->mesh.positions.emplace_back(i & 1 ? 1.f : -1.f, i & 2 ? 1.f : -1.f, i & 4 ? 1.f : -1.f);
    // Each face as two triangles, counter-clockwise seen from outside.
    const std::uint32_t faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& f : faces) {
        c->mesh.triangles.push_back({f[0], f[1], f[2]});
        c->mesh.triangles.push_back({f[0], f[2], f[3]});
    }
    for (int i = 0; i < 8; ++i) c->weights.addRow({{0u, 1.0f}});
    c->skeleton = Skeleton::fromJoints({Joint{"root", -1, {}}});
    c->inverseBinds = inverseBindsFromRest(c->skeleton);
    return c;
}

std::vector<Vec3> transformed(const std::vector<Vec3>& p, const Affine& m) {
    std::vector<Vec3> out;
    for (const Vec3& v : p) out.push_back(m * v);
    return out;
}

TubeRigSpec cylinderSpec() {
    TubeRigSpec s;
    s.joints = 3;
    s.radius = 0.25f;
    s.rings = 31;
    s.sides = 24;
    return s;
}

// The capped tube's volume: a prism on a regular n-gon of circumradius r.
double prismVolume(const TubeRigSpec& s) {
    return 0.5 * s.sides * double(s.radius) * s.radius * std::sin(2 * kPi / s.sides) * s.joints * s.boneLength;
}

}  // namespace

TEST(MeshParts, ACubeIsOneClosedPart) {
    const MeshParts parts = findMeshParts(cube()->mesh);
    EXPECT_EQ(parts.partCount(), 1);
    EXPECT_TRUE(parts.allClosed());
}

TEST(MeshParts, AMissingFaceOpensItsPartOnly) {
    auto c = std::make_shared<Character>(*cube());
    // A second cube, shifted, missing one triangle.
    const auto n = static_cast<std::uint32_t>(c->mesh.positions.size());
    for (int i = 0; i < 8; ++i) c->mesh.positions.push_back(c->mesh.positions[i] + Vec3(5, 0, 0));
    for (int t = 0; t < 11; ++t) {
        const Triangle& tri = c->mesh.triangles[t];
        c->mesh.triangles.push_back({tri[0] + n, tri[1] + n, tri[2] + n});
    }
    const MeshParts parts = findMeshParts(c->mesh);
    EXPECT_EQ(parts.partCount(), 2);
    EXPECT_EQ(parts.closedCount(), 1);
    EXPECT_NEAR(closedVolume(c->mesh.positions, c->mesh.triangles, parts), 8.0, 1e-9);
}

TEST(MeshParts, AFlippedTriangleOpensThePart) {
    auto c = std::make_shared<Character>(*cube());
    std::swap(c->mesh.triangles[3][1], c->mesh.triangles[3][2]);
    EXPECT_EQ(findMeshParts(c->mesh).closedCount(), 0);
}

TEST(MeshParts, ASeamOfDuplicateVerticesStaysClosed) {
    // Split vertex 0 into a copy used by one face: welding joins it back.
    auto c = std::make_shared<Character>(*cube());
    c->mesh.positions.push_back(c->mesh.positions[0]);
    for (std::uint32_t& v : c->mesh.triangles[0]) if (v == 0) v = 8;
    EXPECT_TRUE(findMeshParts(c->mesh).allClosed());
}

TEST(DeformationMetrics, CubeScaledUniformly) {
    const CharacterPtr c = cube();
    const MetricsBasis basis(*c);
    EXPECT_NEAR(basis.restVolume(), 8.0, 1e-9);
    const Affine scale(Eigen::Scaling(1.1f));
    const DeformationMetrics d = basis.measure(transformed(c->mesh.positions, scale));
    EXPECT_NEAR(d.volume, 8.0 * 1.331, 1e-5);
    EXPECT_NEAR(d.volumeChange(), 0.331, 1e-6);
    EXPECT_NEAR(d.strain.max, 0.1, 1e-6);
    EXPECT_NEAR(d.strain.mean, 0.1, 1e-6);
    EXPECT_NEAR(d.strain.p95, 0.1, 1e-6);
    EXPECT_NEAR(d.areaChange.max, 0.21, 1e-6);
    EXPECT_NEAR(d.areaChange.mean, 0.21, 1e-6);
    ASSERT_EQ(d.regions.size(), 1u);
    EXPECT_EQ(d.regions[0].joint, 0);
    EXPECT_NEAR(d.regions[0].restVolume, 8.0, 1e-9);
    EXPECT_NEAR(d.regions[0].change(), 0.331, 1e-6);
}

TEST(DeformationMetrics, CubeMovedRigidlyKeepsEverything) {
    const CharacterPtr c = cube();
    const MetricsBasis basis(*c);
    const Affine motion = Eigen::Translation3f(3, -1, 2) * Eigen::AngleAxisf(0.7f, Vec3(1, 2, 3).normalized());
    const auto moved = transformed(c->mesh.positions, motion);
    const DeformationMetrics d = basis.measure(moved, c->mesh.positions);
    EXPECT_NEAR(d.volumeChange(), 0.0, 1e-6);
    EXPECT_NEAR(d.regions[0].change(), 0.0, 1e-6);
    EXPECT_NEAR(d.strain.max, 0.0, 1e-6);
    EXPECT_NEAR(d.areaChange.max, 0.0, 1e-6);
    // Against the unmoved cube, every face turned by the motion's 0.7 radians... except the
    // faces whose normal lies near the axis; the largest deviation is between 0 and 0.7 rad.
    EXPECT_GT(d.maxNormalDeviationDegrees, 0.0);
    EXPECT_LE(d.maxNormalDeviationDegrees, 0.7 * 180 / kPi + 1e-3);
}

TEST(DeformationMetrics, NormalDeviationIsTheTurnAngle) {
    const CharacterPtr c = cube();
    const MetricsBasis basis(*c);
    // A turn about z by 30 degrees turns the four side faces' normals by 30 degrees (the top
    // and bottom keep theirs).
    const Affine turn(Eigen::AngleAxisf(float(kPi / 6), Vec3::UnitZ()));
    const DeformationMetrics d = basis.measure(transformed(c->mesh.positions, turn), c->mesh.positions);
    EXPECT_NEAR(d.maxNormalDeviationDegrees, 30.0, 1e-4);
}

TEST(DeformationMetrics, FlippedFacesAreCountedAndTheWorstNamed) {
    const CharacterPtr c = cube();
    const MetricsBasis basis(*c);
    // Against itself nothing flips, and there is no worst face.
    DeformationMetrics d = basis.measure(c->mesh.positions, c->mesh.positions);
    EXPECT_EQ(d.flippedFaces, 0);
    EXPECT_EQ(d.worstNormalFace, -1);
    // Mirrored in x (p -> (-x, y, z)), a triangle's computed normal becomes -M n: the four
    // triangles facing +-x keep theirs, the eight facing +-y and +-z turn by 180 degrees.
    std::vector<Vec3> mirrored = c->mesh.positions;
    for (Vec3& p : mirrored) p.x() = -p.x();
    d = basis.measure(mirrored, c->mesh.positions);
    EXPECT_EQ(d.flippedFaces, 8);
    EXPECT_NEAR(d.maxNormalDeviationDegrees, 180.0, 1e-3);
    ASSERT_GE(d.worstNormalFace, 0);
    const Triangle& worst = c->mesh.triangles[static_cast<std::size_t>(d.worstNormalFace)];
    const Vec3 n = (c->mesh.positions[worst[1]] - c->mesh.positions[worst[0]])
                       .cross(c->mesh.positions[worst[2]] - c->mesh.positions[worst[0]]);
    EXPECT_NEAR(n.x(), 0.0f, 1e-6f) << "the worst face is one of those that flipped";
    // A turn by 30 degrees flips nothing.
    const Affine turn(Eigen::AngleAxisf(float(kPi / 6), Vec3::UnitZ()));
    EXPECT_EQ(basis.measure(transformed(c->mesh.positions, turn), c->mesh.positions).flippedFaces, 0);
}

TEST(DeformationMetrics, CylinderVolumeAndStretch) {
    const TubeRigSpec spec = cylinderSpec();
    const CharacterPtr c = makeTubeRig(spec);
    const MetricsBasis basis(*c);
    EXPECT_TRUE(basis.parts().allClosed());
    EXPECT_NEAR(basis.restVolume(), prismVolume(spec), 1e-6);

    // Stretch 1.2x along the axis: volume x1.2; axial edges strain 0.2, ring edges and cap
    // spokes 0, the diagonals in between; lateral triangles' areas x1.2, the caps' unchanged.
    const Affine stretch(Eigen::Scaling(Vec3(1.2f, 1, 1)));
    const auto posed = transformed(c->mesh.positions, stretch);
    const DeformationMetrics d = basis.measure(posed);
    EXPECT_NEAR(d.volumeChange(), 0.2, 1e-5);
    EXPECT_NEAR(d.strain.max, 0.2, 1e-5);
    EXPECT_NEAR(d.areaChange.max, 0.2, 1e-5);
    EXPECT_NEAR(d.areaChange.p95, 0.2, 1e-5);
    const double lateral = 2.0 * spec.sides * (spec.rings - 1), caps = 2.0 * spec.sides;
    EXPECT_NEAR(d.areaChange.mean, 0.2 * lateral / (lateral + caps), 1e-5);

    // Edges: per ring gap, n axial (0.2), n diagonal; per ring, n ring edges (0); 2n spokes (0).
    const double dx = spec.boneLength * spec.joints / (spec.rings - 1);
    const double chord = 2 * spec.radius * std::sin(kPi / spec.sides);
    const double diagonal = std::sqrt(1.44 * dx * dx + chord * chord) / std::sqrt(dx * dx + chord * chord) - 1;
    const double gaps = spec.rings - 1, n = spec.sides;
    const double edges = gaps * 2 * n + spec.rings * n + 2 * n;
    EXPECT_EQ(basis.edges().size(), static_cast<std::size_t>(edges));
    EXPECT_NEAR(d.strain.mean, (gaps * n * 0.2 + gaps * n * diagonal) / edges, 1e-5);
}

TEST(DeformationMetrics, RegionsAreTheSolidsPieces) {
    // The tube's three regions are the cylinder's three thirds (the cuts fall between
    // rings, the caps close them flat): each a prism of a third of the length, to within a
    // ring's spacing; together exactly the whole.
    const TubeRigSpec spec = cylinderSpec();
    const CharacterPtr c = makeTubeRig(spec);
    const MetricsBasis basis(*c);
    const DeformationMetrics rest = basis.measure(c->mesh.positions);
    ASSERT_EQ(rest.regions.size(), 3u);
    const double ring = 1.0 / (spec.rings - 1) * spec.joints;  // spacing along the tube
    double sum = 0;
    for (const RegionVolume& r : rest.regions) {
        EXPECT_NEAR(r.restVolume, prismVolume(spec) / 3, prismVolume(spec) * ring / spec.joints) << r.joint;
        EXPECT_NEAR(r.change(), 0.0, 1e-9);
        sum += r.restVolume;
    }
    EXPECT_NEAR(sum, basis.restVolume(), 1e-9);
    // Scaled by s: each region by s^3. Moved rigidly: unchanged.
    const Affine scale(Eigen::Scaling(1.5f));
    for (const RegionVolume& r : basis.measure(transformed(c->mesh.positions, scale)).regions)
        EXPECT_NEAR(r.change(), 1.5 * 1.5 * 1.5 - 1, 1e-5);
    const Affine motion = Eigen::Translation3f(1, 2, 3) * Eigen::AngleAxisf(2.0f, Vec3::UnitY());
    for (const RegionVolume& r : basis.measure(transformed(c->mesh.positions, motion)).regions)
        EXPECT_NEAR(r.change(), 0.0, 1e-5);
}

TEST(DeformationMetrics, ASqueezedRingLosesItsRegionsVolume) {
    // Squeeze a ring inside joint 1's region to half its radius: the region loses what the
    // two bands beside the ring lose, from prisms to frusta of similar polygons (planar
    // trapezoid sides, so the triangulated volume is the frustum's), computed by hand. The
    // neighbor region keeps its volume.
    const TubeRigSpec spec = cylinderSpec();
    const CharacterPtr c = makeTubeRig(spec);
    const MetricsBasis basis(*c);
    int first = -1;  // the first ring joint 1 dominates
    for (int r = 0; r < spec.rings && first < 0; ++r)
        if (basis.dominantJoint()[r * spec.sides] == 1) first = r;
    ASSERT_GT(first, 0);
    const int ring = first + 2;
    ASSERT_EQ(basis.dominantJoint()[(ring + 2) * spec.sides], 1);
    std::vector<Vec3> posed = c->mesh.positions;
    for (int k = 0; k < spec.sides; ++k) {
        Vec3& p = posed[ring * spec.sides + k];
        p.y() *= 0.5f, p.z() *= 0.5f;
    }
    const DeformationMetrics d = basis.measure(posed);
    // Polygon area n/2 r^2 sin(2 pi / n); frustum h/3 (A1 + A2 + sqrt(A1 A2)).
    const double dx = spec.boneLength * spec.joints / (spec.rings - 1);
    const double area = 0.5 * spec.sides * std::sin(2 * kPi / spec.sides) * spec.radius * spec.radius;
    const double frustum = dx / 3 * (area + area / 4 + std::sqrt(area * area / 4));
    const double lost = 2 * (area * dx - frustum);
    EXPECT_NEAR(d.regions[1].volume, d.regions[1].restVolume - lost, 1e-7);
    EXPECT_NEAR(d.regions[0].volume, d.regions[0].restVolume, 1e-9);
    EXPECT_NEAR(d.volume, basis.restVolume() - lost, 1e-7);
}

TEST(DeformationMetrics, VertexStrainIsTheMeanOfItsEdges) {
    const CharacterPtr c = cube();
    const MetricsBasis basis(*c);
    std::vector<float> strain;
    basis.vertexStrain(transformed(c->mesh.positions, Affine(Eigen::Scaling(1.25f))), strain);
    ASSERT_EQ(strain.size(), 8u);
    for (float s : strain) EXPECT_NEAR(s, 0.25f, 1e-6f);
}
