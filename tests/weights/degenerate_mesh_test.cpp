// Real meshes are imperfect: duplicates, degenerate triangles, hidden pieces, loose vertices.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/weights/bone_heat.hpp"
#include "test_meshes.hpp"

using namespace marionette;
using namespace marionette::testing;

namespace {

BoneHeatOptions noLeaves() {
    BoneHeatOptions o;
    o.leafBoneFraction = 0.0f;
    return o;
}

bool notesMention(const BoneHeatResult& r, const std::string& text) {
    return std::any_of(r.notes.begin(), r.notes.end(), [&](const std::string& n) { return n.find(text) != std::string::npos; });
}

void expectRowsSumToOne(const SkinWeights& w) {
    for (int v = 0; v < w.vertexCount(); ++v) ASSERT_NEAR(w.rowSum(v), 1.0f, 1e-5f) << "vertex " << v;
}

// Splits the arm along a seam: every vertex of the k = 0 column is duplicated and the
// triangles on one side use the copy, as an exporter does at a UV seam.
Mesh splitAlongSeam(const Mesh& in, int sides, std::vector<int>& copies) {
    Mesh m = in;
    std::vector<std::uint32_t> copyOf(m.positions.size(), 0);
    for (int v = 1; v + 1 < in.vertexCount(); v += sides) {
        copyOf[v] = static_cast<std::uint32_t>(m.positions.size());
        copies.push_back(v);
        m.positions.push_back(m.positions[v]);
    }
    for (auto& t : m.triangles) {
        bool touchesLastColumn = false;
        for (auto c : t) touchesLastColumn |= c != 0 && c + 1 != in.positions.size() && (c - 1) % sides == static_cast<std::uint32_t>(sides - 1);
        if (!touchesLastColumn) continue;
        for (auto& c : t)
            if (copyOf[c] != 0) c = copyOf[c];
    }
    return m;
}

}  // namespace

TEST(BoneHeatDegenerate, DuplicatedVerticesAreWeldedAndWeightedAlike) {
    const Arm arm = makeArm(40, 16);
    std::vector<int> originals;
    const Mesh split = splitAlongSeam(arm.mesh, 16, originals);
    const BoneHeatResult whole = computeBoneHeatWeights(arm.skeleton, arm.mesh, noLeaves());
    const BoneHeatResult r = computeBoneHeatWeights(arm.skeleton, split, noLeaves());
    EXPECT_TRUE(notesMention(r, "welded 40 duplicate vertices"));
    expectRowsSumToOne(r.weights);
    for (std::size_t k = 0; k < originals.size(); ++k) {
        const int copy = arm.mesh.vertexCount() + static_cast<int>(k);
        EXPECT_EQ(r.weights.weight(copy, 1), r.weights.weight(originals[k], 1));
    }
    // Welding restores the surface: the weights are those of the unsplit mesh.
    for (int v = 0; v < arm.mesh.vertexCount(); ++v) ASSERT_NEAR(r.weights.weight(v, 1), whole.weights.weight(v, 1), 1e-4f);
}

TEST(BoneHeatDegenerate, DegenerateTrianglesAreSkippedWithoutHarm) {
    Arm arm = makeArm();
    const BoneHeatResult clean = computeBoneHeatWeights(arm.skeleton, arm.mesh, noLeaves());
    arm.mesh.triangles.push_back({5, 5, 6});                                    // repeated corner
    const auto a = static_cast<std::uint32_t>(arm.mesh.positions.size());
    arm.mesh.positions.push_back({0.5f, 0.2f, 0.0f});
    arm.mesh.positions.push_back({0.6f, 0.2f, 0.0f});
    arm.mesh.positions.push_back({0.7f, 0.2f, 0.0f});
    arm.mesh.triangles.push_back({a, a + 1, a + 2});                            // collinear: no area
    const BoneHeatResult r = computeBoneHeatWeights(arm.skeleton, arm.mesh, noLeaves());
    EXPECT_TRUE(notesMention(r, "skipped 2 degenerate triangles"));
    expectRowsSumToOne(r.weights);
    for (int v = 0; v < clean.weights.vertexCount(); ++v) ASSERT_NEAR(r.weights.weight(v, 1), clean.weights.weight(v, 1), 1e-4f);
    // The collinear triangle's corners lie in no proper triangle; they still get weights,
    // from the bone nearest them (the upper arm, x < 1).
    EXPECT_NEAR(r.weights.weight(a, 0), 1.0f, 1e-5f);
}

TEST(BoneHeatDegenerate, APieceThatSeesNoBoneIsWeightedAndReported) {
    // A closed tube, and inside it a second closed tube; the bone runs outside both, so the
    // inner tube's vertices see no bone through the outer surface.
    Mesh mesh;
    appendTube(mesh, 0.0f, 2.0f, 0.5f, 20, 16);
    const int outer = mesh.vertexCount();
    appendTube(mesh, 0.5f, 1.5f, 0.2f, 10, 8);
    const Skeleton s = skeletonAt({{0, 1, 0}, {1, 1, 0}, {2, 1, 0}}, {-1, 0, 1});
    const BoneHeatResult r = computeBoneHeatWeights(s, mesh, noLeaves());
    EXPECT_TRUE(notesMention(r, "1 piece of the mesh (82 vertices) sees no bone at all")) << r.notes.size();
    expectRowsSumToOne(r.weights);
    // Heated from the nearest bones: the inner tube's left end follows joint 0, its right end joint 1.
    EXPECT_GT(r.weights.weight(outer, 0), 0.5f);
    EXPECT_GT(r.weights.weight(mesh.vertexCount() - 1, 1), 0.5f);
}

TEST(BoneHeatDegenerate, LooseVerticesAndEmptyMeshes) {
    Arm arm = makeArm();
    arm.mesh.positions.push_back({1.7f, 3.0f, 0.0f});  // in no triangle
    const BoneHeatResult r = computeBoneHeatWeights(arm.skeleton, arm.mesh, noLeaves());
    expectRowsSumToOne(r.weights);
    EXPECT_NEAR(r.weights.weight(arm.mesh.vertexCount() - 1, 1), 1.0f, 1e-5f);

    const BoneHeatResult empty = computeBoneHeatWeights(arm.skeleton, Mesh{}, noLeaves());
    EXPECT_EQ(empty.weights.vertexCount(), 0);
}

TEST(BoneHeatDegenerate, ASkeletonWithoutBonesBindsEverythingToTheRoot) {
    const Arm arm = makeArm();
    const Skeleton single = skeletonAt({{0, 0, 0}}, {-1});
    const BoneHeatResult r = computeBoneHeatWeights(single, arm.mesh);
    EXPECT_TRUE(notesMention(r, "no bone of nonzero length"));
    for (int v = 0; v < arm.mesh.vertexCount(); ++v) ASSERT_EQ(r.weights.weight(v, 0), 1.0f);
    EXPECT_THROW(computeBoneHeatWeights(Skeleton{}, arm.mesh), std::invalid_argument);
}
