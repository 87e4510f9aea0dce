// The rig linter on crafted bad rigs: each defect is found, with its severity.
#include "core/rig/rig_check.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/weights/bone_heat.hpp"
#include "test_meshes.hpp"

using namespace marionette;
using namespace marionette::testing;

namespace {

// A clean rig: the arm with bone heat weights, at most 4 influences.
Character cleanArm() {
    Arm arm = makeArm(20, 8);
    Character c;
    c.name = "arm";
    c.skeleton = arm.skeleton;
    c.mesh = arm.mesh;
    BoneHeatOptions o;
    o.maxInfluences = 4;
    c.weights = computeBoneHeatWeights(c.skeleton, c.mesh, o).weights;
    c.inverseBinds = inverseBindsFromRest(c.skeleton);
    c.sources = {"arm.skel", "arm.obj", "arm.attach"};  // what the findings name
    return c;
}

// The findings of one severity whose text contains `needle`.
int findings(const std::vector<RigFinding>& all, Severity s, const std::string& needle) {
    int n = 0;
    for (const auto& f : all) n += f.severity == s && f.what.find(needle) != std::string::npos;
    return n;
}

// Replaces vertex v's weight row.
void setRow(SkinWeights& w, int v, const std::vector<std::pair<std::uint32_t, float>>& row) {
    SkinWeights out;
    for (int u = 0; u < w.vertexCount(); ++u) {
        if (u == v) {
            out.addRow(row);
            continue;
        }
        std::vector<std::pair<std::uint32_t, float>> r;
        for (auto i = w.offsets[u]; i < w.offsets[u + 1]; ++i) r.emplace_back(w.joints[i], w.weights[i]);
        out.addRow(r);
    }
    w = out;
}

}  // namespace

TEST(RigCheck, ACleanRigHasNoSeriousFindings) {
    const auto f = checkRig(cleanArm(), {});
    EXPECT_EQ(countSeverity(f, Severity::Serious), 0);
    EXPECT_EQ(countSeverity(f, Severity::Warning), 0) << f.front().what;
}

TEST(RigCheck, FindsRowsThatDoNotSumToOneAndNamesTheLine) {
    Character c = cleanArm();
    setRow(c.weights, 6, {{0, 0.5f}, {1, 0.3f}});
    const auto f = checkRig(c, {});
    EXPECT_EQ(findings(f, Severity::Serious, "arm.attach:7: 1 row does not sum to 1"), 1);
    EXPECT_EQ(findings(f, Severity::Serious, "vertex 7 sums to 0.8"), 1);
}

TEST(RigCheck, FindsNegativeWeightsAndEmptyRows) {
    Character c = cleanArm();
    setRow(c.weights, 3, {{0, 1.5f}, {1, -0.5f}});
    setRow(c.weights, 9, {});
    const auto f = checkRig(c, {});
    EXPECT_EQ(findings(f, Severity::Serious, "arm.attach:4: 1 negative or non-finite weight ("), 1);
    EXPECT_EQ(findings(f, Severity::Serious, "arm.attach:10: 1 vertex has no weight"), 1);
}

TEST(RigCheck, WarnsAboutTooManyInfluencesAndUnfollowedJoints) {
    Character c = cleanArm();
    c.skeleton = skeletonAt({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}, {5, 0, 0}}, {-1, 0, 1, 2, 3, 4});
    setRow(c.weights, 0, {{1, 0.2f}, {2, 0.2f}, {3, 0.2f}, {4, 0.2f}, {5, 0.2f}});
    RigCheckOptions o;
    o.maxInfluences = 4;
    auto f = checkRig(c, o);
    EXPECT_EQ(findings(f, Severity::Warning, "1 vertex has more than 4 influences"), 1);
    EXPECT_EQ(countSeverity(f, Severity::Serious), 0);
    o.maxInfluences = 5;
    f = checkRig(c, o);
    EXPECT_EQ(findings(f, Severity::Warning, "influences"), 0);

    // Nothing follows joint 5 once vertex 0 is rebound; the root is never reported.
    setRow(c.weights, 0, {{1, 1.0f}});
    f = checkRig(c, o);
    EXPECT_EQ(findings(f, Severity::Warning, "2 joints move no vertex: joint 3 'j3', joint 4 'j4'"), 1);
    EXPECT_EQ(findings(f, Severity::Note, "joint 5 'j5', an end joint, moves no vertex (usual for an end marker, such as a fingertip)"), 1);
    EXPECT_EQ(findings(f, Severity::Warning, "'j0'"), 0);
}

TEST(RigCheck, FindsZeroLengthBonesAndBonesParallelToZ) {
    Character c = cleanArm();
    c.skeleton = skeletonAt({{0, 0, 0}, {0, 0, 0}, {0, 0, 1}}, {-1, 0, 1});
    const auto f = checkRig(c, {});
    EXPECT_EQ(findings(f, Severity::Note, "arm.skel: 1 zero-length bone: joint 0 'j0' -> joint 1 'j1'"), 1);
    EXPECT_EQ(findings(f, Severity::Warning, "arm.skel: 1 bone nearly parallel to z (within 0.81 degrees"), 1);
    EXPECT_EQ(findings(f, Severity::Warning, "joint 1 'j1' -> joint 2 'j2'"), 1);
}

TEST(RigCheck, BonesNearlyParallelToZAreFoundWithinTheirAngleOnly) {
    Character c = cleanArm();
    const float near = 0.5f * 3.14159265f / 180.0f, far = 2.0f * 3.14159265f / 180.0f;
    c.skeleton = skeletonAt({{0, 0, 0}, {std::sin(near), 0, std::cos(near)}, {0, 0, 0}, {std::sin(far), 0, -std::cos(far)}},
                            {-1, 0, 0, 2});
    const auto f = checkRig(c, {});
    EXPECT_EQ(findings(f, Severity::Warning, "1 bone nearly parallel to z (within 0.81 degrees"), 1);
    EXPECT_EQ(findings(f, Severity::Warning, "joint 0 'j0' -> joint 1 'j1'"), 1);
    EXPECT_EQ(findings(f, Severity::Warning, "'j3'"), 0);
}

TEST(RigCheck, FindsDegenerateTriangles) {
    Character c = cleanArm();
    c.mesh.triangles.push_back({4, 4, 5});
    const auto f = checkRig(c, {});
    EXPECT_EQ(findings(f, Severity::Warning, "arm.obj: 1 degenerate triangle,"), 1);
    EXPECT_EQ(findings(f, Severity::Warning, "5 5 6"), 1);
}

TEST(RigCheck, DuplicateVerticesAreSeriousOnlyWhenTheirWeightsDiffer) {
    Character c = cleanArm();
    const int v = 30;
    c.mesh.positions.push_back(c.mesh.positions[v]);
    std::vector<std::pair<std::uint32_t, float>> same;
    for (auto i = c.weights.offsets[v]; i < c.weights.offsets[v + 1]; ++i) same.emplace_back(c.weights.joints[i], c.weights.weights[i]);
    c.weights.addRow(same);
    auto f = checkRig(c, {});
    EXPECT_EQ(findings(f, Severity::Note, "1 duplicate vertex shares"), 1);
    EXPECT_EQ(countSeverity(f, Severity::Serious), 0);

    setRow(c.weights, c.mesh.vertexCount() - 1, {{1, 1.0f}});  // the twin follows another joint: a tear
    f = checkRig(c, {});
    EXPECT_EQ(findings(f, Severity::Serious, "1 duplicate vertex has other weights than its twin"), 1);
    EXPECT_EQ(findings(f, Severity::Serious, "vertex " + std::to_string(c.mesh.vertexCount()) + " and vertex 31"), 1);
}
