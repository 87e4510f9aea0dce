#include "core/skinning/reference_skinning.hpp"
#include "core/skinning/skinning_method.hpp"

#include <gtest/gtest.h>

#include <set>

#include "core/io/asset_spec.hpp"
#include "core/scene/instance.hpp"
#include "test_support.hpp"

using namespace marionette;

namespace {

CharacterPtr model1() { return loadCourseModel(1); }

std::set<int> descendantsOf(const Skeleton& s, int joint) {
    std::set<int> out{joint};
    for (int j : s.topologicalOrder())
        if (s.joint(j).parent >= 0 && out.count(s.joint(j).parent)) out.insert(j);
    return out;
}

}  // namespace

TEST(Skinning, HandComputedBlend) {
    // One vertex at (1,0,0), half on a joint translated by +2y, half on one rotated 90deg about z.
    SkinWeights w;
    w.addRow({{0, 0.5f}, {1, 0.5f}});
    AffineList m(2, Affine::Identity());
    m[0].translate(Vec3(0, 2, 0));
    m[1].rotate(Eigen::AngleAxisf(1.5707963f, Vec3::UnitZ()));
    std::vector<Vec3> out;
    skinLinearBlendReference({Vec3(1, 0, 0)}, w, m, out);
    // 0.5*(1,2,0) + 0.5*(0,1,0)
    EXPECT_TRUE(out[0].isApprox(Vec3(0.5f, 1.5f, 0.0f), 1e-6f)) << out[0].transpose();
}

TEST(Skinning, ZeroPoseReproducesTheBindMesh) {
    SKIP_WITHOUT_COURSE_DATA();
    Instance posed(model1());
    const auto& bind = model1()->mesh.positions;
    const auto& out = posed.positions();
    ASSERT_EQ(out.size(), bind.size());
    for (std::size_t v = 0; v < bind.size(); ++v) ASSERT_TRUE(out[v].isApprox(bind[v], 1e-5f)) << v;
    for (const Affine& m : posed.skinTransforms()) EXPECT_TRUE(m.matrix().isIdentity(1e-5f));
}

TEST(Skinning, RotatingAJointMovesOnlyItsVerticesAndItsDescendants) {
    SKIP_WITHOUT_COURSE_DATA();
    const CharacterPtr c = model1();
    const Skeleton& s = c->skeleton;
    for (int joint : {3, 6, 11}) {
        Instance posed(c);
        posed.setJointTransform(joint, 0.4f, -0.3f, 0.5f);
        const auto moved = descendantsOf(s, joint);
        const auto& out = posed.positions();
        int movedCount = 0;
        for (int v = 0; v < c->mesh.vertexCount(); ++v) {
            bool influenced = false;
            for (auto i = c->weights.offsets[v]; i < c->weights.offsets[v + 1]; ++i)
                influenced |= moved.count(static_cast<int>(c->weights.joints[i])) > 0;
            const bool didMove = !out[v].isApprox(c->mesh.positions[v], 1e-6f);
            if (!influenced) {
                ASSERT_FALSE(didMove) << "vertex " << v << " moved for joint " << joint;
            }
            movedCount += didMove;
        }
        EXPECT_GT(movedCount, 100) << joint;
    }
}

TEST(Skinning, SingleInfluenceVerticesMoveRigidly) {
    SKIP_WITHOUT_COURSE_DATA();
    const CharacterPtr c = model1();
    Instance posed(c);
    posed.setJointTransform(1, 0.2f, 0.1f, -0.3f);
    posed.setJointTransform(6, 0.9f, 0.0f, 0.4f);
    const auto& out = posed.positions();
    const auto& m = posed.skinTransforms();
    int checked = 0;
    for (int v = 0; v < c->mesh.vertexCount(); ++v) {
        if (c->weights.influenceCount(v) != 1) continue;
        const int j = static_cast<int>(c->weights.joints[c->weights.offsets[v]]);
        ASSERT_TRUE(out[v].isApprox(m[j] * c->mesh.positions[v], 1e-5f));
        ++checked;
    }
    EXPECT_GT(checked, 0);
}

TEST(Skinning, InstanceRecomputesOnEveryChange) {
    SKIP_WITHOUT_COURSE_DATA();
    Instance posed(model1());
    const std::vector<Vec3> first = posed.positions();
    posed.setJointTransform(3, 1.0f, 0, 0);
    const std::vector<Vec3> second = posed.positions();
    EXPECT_NE(first, second);
    posed.resetPose();
    EXPECT_EQ(first, posed.positions());
    // T_j changes with the pose; B_j^-1 does not.
    posed.setJointTransform(0, 0, 1.0f, 0);
    EXPECT_FALSE(posed.jointWorld()[0].isApprox(model1()->skeleton.restWorld(0)));
}

TEST(Skinning, FaceNormalsComeFromTheSkinnedTriangles) {
    SKIP_WITHOUT_COURSE_DATA();
    // The whole body turns 90 degrees about z at the root: every face normal must be its
    // rest normal turned the same way (computed from the rest mesh, not the skinned one).
    Instance posed(model1());
    posed.setJointTransform(0, 0, 0, 1.5707963f);
    const Mat3 turn = Eigen::AngleAxisf(1.5707963f, Vec3::UnitZ()).toRotationMatrix();
    const auto& mesh = model1()->mesh;
    std::vector<Vec3> rest;
    faceNormals(mesh.positions, mesh.triangles, rest);
    const auto& n = posed.faceNormals();
    ASSERT_EQ(n.size(), rest.size());
    int checked = 0;
    for (std::size_t f = 0; f < n.size(); ++f) {
        // Slivers' normals swing with float rounding: check triangles of a real area only.
        const auto& [a, b, c] = mesh.triangles[f];
        if ((mesh.positions[b] - mesh.positions[a]).cross(mesh.positions[c] - mesh.positions[a]).norm() < 1e-6f) continue;
        ASSERT_TRUE(n[f].isApprox(turn * rest[f], 1e-3f))
            << f << ": " << n[f].transpose() << " want " << (turn * rest[f]).transpose();
        ASSERT_NEAR(n[f].norm(), 1.0f, 1e-5f);
        ++checked;
    }
    EXPECT_GT(checked, 26000);
}
